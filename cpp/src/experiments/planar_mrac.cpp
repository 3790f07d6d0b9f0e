#include "mobman/experiments/planar_mrac.hpp"

#include "mobman/experiments/planar_adaptive_run.hpp"

namespace mobman::sim {

Log run_planar_mrac(const DecoupledPlanarPlant& plant, const PlanarMracOptions& options,
                    const BaseTrajectory& reference, const PlanarMracSettings& settings) {
  const DecoupledPlanarPlant::State x0 =
      planar_adaptive::initial_plant_state(settings.initial_pose, settings.initial_velocity);
  const PlanarMrac mrac(options);
  return planar_adaptive::run(plant, mrac, reference, x0, settings.loop, true);
}

Log planar_step_response(const DecoupledPlanarPlant& plant, const PlanarMracOptions& options, double step,
                         const LoopSettings& loop) {
  planar_adaptive::require_step(step);
  PlanarMrac mrac(options);
  mrac.set_frozen(true);
  return planar_adaptive::run(plant, mrac, planar_adaptive::StepReference{step},
                              DecoupledPlanarPlant::State::Zero(), loop, false);
}

}  // namespace mobman::sim
