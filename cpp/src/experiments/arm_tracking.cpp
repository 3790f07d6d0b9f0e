#include "mobman/experiments/arm_tracking.hpp"

#include "mobman/model/joint_limits.hpp"

namespace mobman {

ArmModel true_arm(const ArmModel& arm, const ArmTrackingOptions& o) {
  return scaled_model(with_friction_smoothing(arm, o.plant.friction_smoothing_velocity),
                      {1.0, 1.0, o.plant.friction_scale}, "plant");
}

ArmModel believed_arm(const ArmModel& truth, const ArmTrackingOptions& o) { return scaled_model(truth, o.model); }

namespace {

// The plant from x0 along ref under the controller of `c` on the controller's model `belief`.
sim::RunResult run_controlled(const ArmPlant& plant, const ArmModel& belief, const ArmControllerOptions& c,
                              const JointReference& ref, const ArmPlant::State& x0, const sim::LoopSettings& loop) {
  const JointGains gains = c.gains();
  if (c.kind == ArmControllerKind::kComputedTorque) {
    ComputedTorque ctl(belief, gains, c.friction_compensation, c.hold_compensation ? loop.dt : 0.0);
    return sim::run(plant, ctl, ref, x0, loop);
  }
  PdGravity ctl(belief, gains, ref.sample(loop.t0).q, c.friction_compensation);
  return sim::run(plant, ctl, ref, x0, loop);
}

}  // namespace

ArmTrackingResult run_arm_tracking(const ArmModel& arm, const ArmTrackingOptions& o) {
  validate(o);
  const ArmModel truth = true_arm(arm, o), belief = believed_arm(truth, o);
  const sim::LoopSettings loop = o.simulation.loop();
  const CartesianPath path = o.trajectory.path.path();
  path.validate("trajectory");
  ArmTrackingResult res;
  const JointReference ref(truth, path, o.trajectory.on_grid(loop.t0, loop.dt, loop.steps), res.report);
  if (!res.report.complete) return res;
  const ArmPlant plant(truth, o.plant.disturbance, o.noise);
  const ArmReferenceSample r0 = ref.sample(loop.t0);
  const Vector7d q0 = r0.q - o.initial_error;
  require_within_limits(truth, q0, "initial_error: q(0) = q_d(0) - initial_error");
  res.run = run_controlled(plant, belief, o.controller, ref, ArmPlant::state(q0, r0.qd), loop);
  return res;
}

sim::RunResult run_arm_joint_tracking(const ArmModel& truth, const ArmModel& model, const JointReference& reference,
                                      const ArmControllerOptions& controller,
                                      const sim::SimulationOptions& simulation) {
  validate(controller, "controller");
  validate(simulation, "simulation");
  sim::LoopSettings loop = simulation.loop("simulation");
  if (std::abs(loop.dt - reference.dt()) > 1e-12 * reference.dt())
    throw ModelError("simulation.dt: must be the reference's period " + std::to_string(reference.dt()) + " s, got " +
                     std::to_string(loop.dt));
  if (loop.steps > reference.steps())
    throw ModelError("simulation.duration: the reference has " + std::to_string(reference.steps()) +
                     " samples, the run needs " + std::to_string(loop.steps));
  loop.t0 = reference.t0();
  const ArmPlant plant(truth);
  const ArmReferenceSample r0 = reference.sample(loop.t0);
  return run_controlled(plant, model, controller, reference, ArmPlant::state(r0.q, r0.qd), loop);
}

FeasibilityReport arm_path_feasibility(const ArmModel& arm, const ArmPathOptions& p, double duration, double dt) {
  validate(p, "trajectory");
  sim::SimulationOptions s;
  s.duration = duration;
  s.dt = dt;
  validate(s, "");  // duration and dt: the arguments' names
  const sim::LoopSettings loop = s.loop();
  const CartesianPath path = p.path.path();
  path.validate("trajectory");
  return check_feasibility(arm, path, p.on_grid(loop.t0, loop.dt, loop.steps));
}

}  // namespace mobman
