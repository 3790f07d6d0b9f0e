#include "mobman/experiments/mobile_manipulation.hpp"

#include <string>

#include "mobman/model/model_scaling.hpp"
#include "mobman/model/parameter_check.hpp"

namespace mobman {

void MobileManipulationOptions::check(const std::string& where) const {
  const sim::LoopSettings loop = simulation.loop(where);
  controller.base.check_rate(loop.dt, options::join(where, "controller.base"), options::join(where, "dt"));
  if (!payload) return;
  payload->check(options::join(where, "payload"));
  if (!(payload->pick_time >= loop.t0 && payload->pick_time < loop.t0 + simulation.duration))
    throw ModelError(options::join(where, "payload.pick_time") + ": must be within the run [" +
                     format_value(loop.t0) + ", " + format_value(loop.t0 + simulation.duration) + ") s, got " +
                     format_value(payload->pick_time));
}

namespace {

MobileManipulator with_smooth_friction(const MobileManipulator& m, double delta) {
  return MobileManipulator(with_friction_smoothing(m.arm(), delta, "friction_smoothing_velocity"), m.base(), m.body(),
                           m.mount(), m.limits(), m.name(), m.base_link());
}

}  // namespace

sim::RunResult run_mobile_manipulation(const MobileManipulator& robot, const MobileManipulationOptions& o) {
  validate(o);
  const MobileManipulator model = with_smooth_friction(robot, o.friction_smoothing_velocity);
  const sim::LoopSettings loop = o.simulation.loop();
  const WholeBodyTask task(o.task);
  const WholeBodyReach reach = whole_body_reach(model, task, loop);
  if (!reach.feasible) throw ModelError("task: " + reach.summary());
  const WholeBodyPlant plant(model, o.payload);
  MobileManipulationController controller(model, o.controller, loop.dt, o.payload);
  return sim::run(plant, controller, task, WholeBodyPlant::state(o.initial_configuration, Eigen::Matrix<double, 10, 1>::Zero()),
                  loop);
}

}  // namespace mobman
