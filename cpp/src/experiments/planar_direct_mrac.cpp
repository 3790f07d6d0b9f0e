#include "mobman/experiments/planar_direct_mrac.hpp"

#include "mobman/experiments/planar_adaptive_run.hpp"

namespace mobman::sim {
namespace {

// The direct controller with the x law's parameters held at theta_x.
class FrozenDirectMrac : public PlanarDirectMrac {
 public:
  FrozenDirectMrac(const PlanarDirectMracOptions& o, const Eigen::Vector4d& theta_x) : PlanarDirectMrac(o) {
    if (!theta_x.allFinite()) throw ModelError("theta_x: must be finite");
    set_frozen(true);
    theta_x_ = theta_x;
  }
  State initial_state() const noexcept {
    State x = PlanarDirectMrac::initial_state();
    x.segment<4>(kAxisStates - 4) = theta_x_;
    return x;
  }
  // Frozen: the parameters are not projected (the step response of the given theta).
  State constrain(const State& xc) const noexcept { return xc; }

 private:
  Eigen::Vector4d theta_x_;
};

}  // namespace

Log run_planar_direct_mrac(const DecoupledPlanarPlant& plant, const PlanarDirectMracOptions& options,
                           const BaseTrajectory& reference, const PlanarMracSettings& settings) {
  const DecoupledPlanarPlant::State x0 =
      planar_adaptive::initial_plant_state(settings.initial_pose, settings.initial_velocity);
  const PlanarDirectMrac mrac(options);
  return planar_adaptive::run(plant, mrac, reference, x0, settings.loop, true);
}

Log planar_direct_step_response(const DecoupledPlanarPlant& plant, const PlanarDirectMracOptions& options,
                                const Eigen::Vector4d& theta_x, double step, const LoopSettings& loop) {
  planar_adaptive::require_step(step);
  const FrozenDirectMrac mrac(options, theta_x);
  return planar_adaptive::run(plant, mrac, planar_adaptive::StepReference{step},
                              DecoupledPlanarPlant::State::Zero(), loop, false);
}

}  // namespace mobman::sim
