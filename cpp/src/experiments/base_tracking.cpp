#include "mobman/experiments/base_tracking.hpp"

#include <string>

namespace mobman {

ConstrainedPlant::State constrained_state(const Eigen::Vector3d& pose, const Eigen::Vector3d& body_velocity) {
  return ConstrainedPlant::state(pose, Eigen::Vector2d(body_velocity(0), body_velocity(2)));
}

void require_reference_covers(const BaseTrajectory& reference, const sim::LoopSettings& loop) {
  const double end = reference.end_time();
  const double t_last = loop.t0 + static_cast<double>(loop.steps - 1) * loop.dt;
  if (t_last > end + 1e-12)
    throw ModelError("duration: the reference ends at t = " + std::to_string(end) +
                     " s, the simulation runs to " + std::to_string(t_last) + " s");
}

sim::RunResult run_base_tracking(const BaseParams& plant, const BaseParams& model, const BaseTrajectory& reference,
                                 const BaseTrackingOptions& o) {
  validate(o);
  const sim::LoopSettings loop = o.simulation.loop();
  require_reference_covers(reference, loop);
  PiBaseTracking ctl(model, o.controller.kinematic, o.controller.velocity, loop.dt);
  if (o.plant == BasePlantKind::kFreeBody)
    return sim::run(FreeBodyPlant(plant), ctl, reference, FreeBodyPlant::state(o.initial_pose, o.initial_velocity), loop);
  return sim::run(ConstrainedPlant(plant), ctl, reference, constrained_state(o.initial_pose, o.initial_velocity),
                  loop);
}

}  // namespace mobman
