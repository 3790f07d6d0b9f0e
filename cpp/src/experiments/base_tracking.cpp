#include "mobman/experiments/base_tracking.hpp"

#include <cmath>

namespace mobman::sim {

BaseRecorder::BaseRecorder(Log& log, const BaseTrackingController& controller, const BaseParams& plant_params)
    : log_(log),
      ctl_(controller),
      p_(plant_params),
      t_(log.add("t", 1)),
      pose_(log.add("pose", 3)),
      vel_(log.add("body_velocity", 3)),
      cur_(log.add("current", 2)),
      wheel_(log.add("wheel_speed", 2)),
      rpose_(log.add("reference_pose", 3)),
      reta_(log.add("reference_eta", 2)),
      etac_(log.add("velocity_command", 2)),
      err_(log.add("tracking_error", 3)),
      volt_(log.add("voltage", 2)),
      tau_(log.add("side_torque", 2)),
      demand_(log.add("torque_demand", 2)),
      limit_(log.add("current_limit", 2)) {}

void BaseRecorder::record(int k, double t, const BaseMeasurement& y, const BaseReferenceSample& r,
                          const Eigen::Vector2d& u) noexcept {
  log_.put(t_, k, t);
  log_.put(pose_, k, y.pose);
  log_.put(vel_, k, y.body_velocity);
  log_.put(cur_, k, y.current);
  log_.put(wheel_, k, y.wheel_speed);
  log_.put(rpose_, k, r.q);
  log_.put(reta_, k, r.eta);
  log_.put(etac_, k, ctl_.velocity_command());
  log_.put(err_, k, ctl_.tracking_error());
  log_.put(volt_, k, u);
  log_.put(tau_, k, side_torques(p_, y.current));
  log_.put(demand_, k, ctl_.velocity().torque_demand());
  log_.put(limit_, k, ctl_.velocity().current_limit());
}

namespace {

template <class Plant, class State>
BaseTrackingResult run_with(const Plant& plant, State x, BaseTrackingController& ctl, const BaseTrajectory& ref,
                            const BaseTrackingSettings& s) {
  BaseTrackingResult res{Log(s.loop.steps), {}};
  BaseRecorder rec(res.log, ctl, plant.params());
  res.loop = run_loop(plant, ctl, ref, x, s.loop, rec);
  return res;
}

}  // namespace

BaseTrackingResult run_base_tracking(const BaseParams& plant, const BaseParams& model,
                                     const KinematicTrackingGains& kinematic, const VelocityControllerGains& velocity,
                                     const BaseTrajectory& reference, const BaseTrackingSettings& s) {
  validate(s.loop);
  if (!s.initial_pose.allFinite() || !s.initial_body_velocity.allFinite())
    throw ModelError("simulation.initial_pose/initial_velocity: must be finite");
  const double end = reference.end_time();
  const double t_last = s.loop.t0 + (s.loop.steps - 1) * s.loop.dt;
  if (t_last > end + 1e-12)
    throw ModelError("simulation.duration: the reference ends at t = " + std::to_string(end) +
                     " s, the simulation runs to " + std::to_string(t_last) + " s");
  BaseTrackingController ctl(model, kinematic, velocity, s.loop.dt);
  if (s.plant == BasePlantKind::kFreeBody) {
    const FreeBodyPlant p(plant);
    return run_with(p, FreeBodyPlant::state(s.initial_pose, s.initial_body_velocity), ctl, reference, s);
  }
  const ConstrainedPlant p(plant);
  const Eigen::Vector2d eta(s.initial_body_velocity(0), s.initial_body_velocity(2));
  return run_with(p, ConstrainedPlant::state(s.initial_pose, eta), ctl, reference, s);
}

}  // namespace mobman::sim
