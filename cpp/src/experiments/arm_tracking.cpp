#include "mobman/experiments/arm_tracking.hpp"

#include "mobman/kinematics/forward_kinematics.hpp"

namespace mobman::sim {

ArmRecorder::ArmRecorder(Log& log, const ArmPlant& plant)
    : log_(log),
      plant_(plant),
      t_(log.add("t", 1)),
      q_(log.add("q", 7)),
      qd_(log.add("qd", 7)),
      qr_(log.add("q_d", 7)),
      qdr_(log.add("qd_d", 7)),
      qddr_(log.add("qdd_d", 7)),
      tau_(log.add("tau", 7)),
      demand_(log.add("tau_demand", 7)),
      ee_(log.add("ee_position", 3)),
      eed_(log.add("ee_desired", 3)) {}

void ArmRecorder::operator()(int k, double t, const ArmPlant::State& x, const ArmMeasurement& /*y*/,
                             const ArmReferenceSample& r, const Vector7d& u) noexcept {
  log_.put(t_, k, t);
  log_.put(q_, k, x.head<7>());
  log_.put(qd_, k, x.tail<7>());
  log_.put(qr_, k, r.q);
  log_.put(qdr_, k, r.qd);
  log_.put(qddr_, k, r.qdd);
  log_.put(tau_, k, plant_.applied(u));
  log_.put(demand_, k, u);
  log_.put(ee_, k, forward_kinematics(plant_.model(), x.head<7>()).p);
  log_.put(eed_, k, r.position);
}

namespace {

template <class Controller>
ArmTrackingResult run_with(const ArmPlant& plant, Controller& ctl, const JointReference& ref,
                           const ArmTrackingSettings& s) {
  const ArmReferenceSample r0 = ref.sample(s.loop.t0);
  ArmPlant::State x = ArmPlant::state(r0.q - s.initial_error, r0.qd);
  ArmTrackingResult res{Log(s.loop.steps), {}};
  ArmRecorder rec(res.log, plant);
  res.loop = run_loop(plant, ctl, ref, x, s.loop, rec);
  return res;
}

}  // namespace

ArmTrackingResult run_arm_tracking(const ArmModel& plant_model, const ArmModel& controller_model,
                                   const JointReference& reference, const ArmTrackingSettings& s) {
  validate(s.loop);
  if (!s.initial_error.allFinite()) throw ModelError("simulation.initial_error: must be finite");
  if (reference.steps() < s.loop.steps)
    throw ModelError("trajectory: the joint reference has " + std::to_string(reference.steps()) +
                     " samples, the simulation needs " + std::to_string(s.loop.steps) +
                     " (the path is infeasible: see the feasibility report)");
  for (int i = 0; i < 7; ++i)
    if (!(s.gains.kp(i) > 0 && s.gains.kd(i) > 0))
      throw ModelError("controller: gains must be > 0 (use JointGains::from_frequency)");
  const ArmPlant plant(plant_model, s.disturbance, s.noise);
  if (s.controller == ArmControllerKind::kComputedTorque) {
    ComputedTorque ctl(controller_model, s.gains, s.friction_compensation, s.hold_compensation ? s.loop.dt : 0.0);
    return run_with(plant, ctl, reference, s);
  }
  PdGravity ctl(controller_model, s.gains, reference.sample(s.loop.t0).q, s.friction_compensation);
  return run_with(plant, ctl, reference, s);
}

}  // namespace mobman::sim
