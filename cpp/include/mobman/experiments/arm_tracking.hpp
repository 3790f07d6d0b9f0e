#pragma once
// The arm's computed-torque tracking experiment (seed §3.2.7-3.2.8, Figs
// 3.6-3.14) as a configuration of the loop (sim/loop.hpp): ArmPlant (true
// model, friction, disturbance, saturation, noise), a controller of the
// ArmController interface (ComputedTorque or PdGravity, on the controller's
// model) and a precomputed JointReference, recorded into a Log.
#include "mobman/control/arm/computed_torque.hpp"
#include "mobman/control/arm/pd_gravity.hpp"
#include "mobman/plants/arm_plant.hpp"
#include "mobman/references/joint_reference.hpp"
#include "mobman/sim/log.hpp"
#include "mobman/sim/loop.hpp"

namespace mobman::sim {

enum class ArmControllerKind { kComputedTorque, kPdGravity };

// Channels, per sample k at t_k [units, frame]:
//   t [s]; q, qd (true state) [rad, rad/s]; q_d, qd_d, qdd_d (reference);
//   tau: applied torques (saturated) [N m]; tau_demand: the controller's output;
//   ee_position: flange origin of the true q, base frame [m]; ee_desired: the path's.
class ArmRecorder {
 public:
  ArmRecorder(Log& log, const ArmPlant& plant);
  void operator()(int k, double t, const ArmPlant::State& x, const ArmMeasurement& y, const ArmReferenceSample& r,
                  const Vector7d& u) noexcept;

 private:
  Log& log_;
  const ArmPlant& plant_;
  int t_, q_, qd_, qr_, qdr_, qddr_, tau_, demand_, ee_, eed_;
};

struct ArmTrackingSettings {
  LoopSettings loop;  // dt, steps, substeps, integrator, t0 (the reference's grid must match)
  ArmControllerKind controller = ArmControllerKind::kComputedTorque;
  JointGains gains;   // JointGains::from_frequency
  bool friction_compensation = true;
  bool hold_compensation = true;  // ComputedTorque evaluated mid-interval (hold_interval = loop.dt)
  ArmDisturbance disturbance;
  ArmNoise noise;
  Vector7d initial_error = Vector7d::Zero();  // q(t0) = q_d(t0) - initial_error [rad]; qd(t0) = qd_d(t0)
};

struct ArmTrackingResult {
  Log log;
  LoopResult loop;
};

// `plant_model` is the true arm, `controller_model` the controller's model of
// it (equal for an exact model). Throws ModelError on bad settings or a
// reference that does not cover the loop's grid (an infeasible path).
ArmTrackingResult run_arm_tracking(const ArmModel& plant_model, const ArmModel& controller_model,
                                   const JointReference& reference, const ArmTrackingSettings& settings);

}  // namespace mobman::sim
