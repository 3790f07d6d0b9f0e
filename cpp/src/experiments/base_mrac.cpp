#include "mobman/experiments/base_mrac.hpp"

#include <string>

namespace mobman {

void BaseMracOptions::check(const std::string& where) const {
  if (payload && plant != BasePlantKind::kFreeBody)
    throw ModelError(options::join(where, "payload") + ": only the free-body plant carries a payload");
  sim::step_count(duration, dt, where);
  controller.check_rate(dt, options::join(where, "controller"), options::join(where, "dt"));
  if (payload) payload->require_within(duration, options::join(where, "payload"));
}

void StepOptions::check(const std::string& where) const {
  if (size == 0.0) throw ModelError(options::join(where, "size") + ": must be non-zero");
}

namespace {

// `where` names the table of duration in errors.
sim::LoopSettings loop_of(double duration, double dt, const std::string& where) {
  sim::SimulationOptions s;
  s.duration = duration;
  s.dt = dt;
  validate(s, where);
  return s.loop(where);
}

}  // namespace

sim::RunResult run_base_mrac(const BaseParams& plant, const BaseParams& model, const BaseTrajectory& reference,
                             const BaseMracOptions& o) {
  validate(o);
  const sim::LoopSettings loop = loop_of(o.duration, o.dt, "");
  require_reference_covers(reference, loop);
  MracBaseTracking ctl(model, o.kinematic, o.controller, loop.dt);
  ctl.velocity().reset_model(Eigen::Vector2d(o.initial_velocity(0), o.initial_velocity(2)));
  if (o.plant == BasePlantKind::kConstrained)
    return sim::run(ConstrainedPlant(plant), ctl, reference, constrained_state(o.initial_pose, o.initial_velocity),
                    loop);
  return sim::run(FreeBodyPlant(plant, o.payload), ctl, reference,
                  FreeBodyPlant::state(o.initial_pose, o.initial_velocity), loop);
}

sim::RunResult base_mrac_step_response(const BaseParams& plant, const BaseParams& model,
                                       const VelocityMracOptions& controller, const Eigen::Vector2d& theta,
                                       const StepOptions& step, double dt) {
  validate(step, "step");
  if (!theta.allFinite()) throw ModelError("theta: the estimates [m, J] must be finite");
  MracVelocityStep ctl(model, controller, dt, Eigen::Vector2d(step.size, 0.0));
  ctl.velocity().set_estimates(theta);
  ctl.velocity().set_frozen(true);
  return sim::run(FreeBodyPlant(plant), ctl, NoBaseMotion{}, FreeBodyPlant::State::Zero(), loop_of(step.duration, dt, "step"));
}

}  // namespace mobman
