#pragma once
// The arm's computed-torque tracking experiment (seed §3.2.7-3.2.8, Figs
// 3.6-3.14): the arm plant (true model, friction, disturbance, saturation,
// noise, plants/arm_plant.hpp), a joint-torque controller on the
// controller's own model (computed torque or PD + gravity, control/arm/) and
// the joint reference of a flange path (references/joint_reference.hpp), run
// and recorded by sim::run. ArmTrackingOptions is the experiment's
// configuration (python/mobman/data/arm_tracking.toml).
#include <optional>

#include "mobman/control/arm/computed_torque.hpp"
#include "mobman/control/arm/pd_gravity.hpp"
#include "mobman/model/model_scaling.hpp"
#include "mobman/options.hpp"
#include "mobman/plants/arm_plant.hpp"
#include "mobman/references/joint_reference.hpp"
#include "mobman/sim/run.hpp"

namespace mobman {

enum class ArmControllerKind { kComputedTorque, kPdGravity };

// [controller]: which law, its gains and compensations.
struct ArmControllerOptions {
  ArmControllerKind kind = ArmControllerKind::kComputedTorque;
  Vector7d natural_frequency = Vector7d::Constant(kUnset);  // w per joint [rad/s]: K_P = w^2
  Vector7d damping = Vector7d::Constant(kUnset);            // zeta per joint: K_D = 2 zeta w
  bool friction_compensation = true;  // F_hat(qd) of the controller's model in the law
  bool hold_compensation = true;      // computed torque evaluated mid-interval (control/arm/computed_torque.hpp)
  static auto fields() {
    using S = ArmControllerOptions;
    using namespace options;
    return std::make_tuple(
        option("kind", &S::kind, "the control law"),
        option("natural_frequency", &S::natural_frequency, positive(), "w per joint, K_P = w^2 [rad/s]"),
        option("damping", &S::damping, positive(), "zeta per joint, K_D = 2 zeta w"),
        option("friction_compensation", &S::friction_compensation, "F_hat(qd) of the controller's model in the law"),
        option("hold_compensation", &S::hold_compensation,
               "computed torque evaluated at the middle of the hold interval (removes the O(dt) lag)"));
  }
  JointGains gains() const { return JointGains::from_frequency(natural_frequency, damping); }
};

// [plant]: the true arm's friction model and the disturbance torque.
struct ArmTrackingPlantOptions {
  double friction_smoothing_velocity = kUnset;  // delta of tanh(qd/delta) [rad/s]
  double friction_scale = kUnset;               // the true friction coefficients x this
  ArmDisturbance disturbance;
  static auto fields() {
    using S = ArmTrackingPlantOptions;
    using namespace options;
    return std::make_tuple(
        option("friction_smoothing_velocity", &S::friction_smoothing_velocity, positive(),
               "delta of the smooth friction tanh(qd/delta) [rad/s]"),
        option("friction_scale", &S::friction_scale, non_negative(), "the true friction coefficients x this"),
        inline_options("disturbance", &S::disturbance, "joint torque disturbance"));
  }
};

struct ArmTrackingOptions {
  sim::SimulationOptions simulation;
  Vector7d initial_error = Vector7d::Constant(kUnset);  // q(t0) = q_d(t0) - initial_error [rad]; qd(t0) = qd_d(t0)
  ArmPathOptions trajectory;
  ArmControllerOptions controller;
  ModelScaling model;  // the controller's model relative to the true arm
  ArmTrackingPlantOptions plant;
  ArmNoise noise;
  static auto fields() {
    using S = ArmTrackingOptions;
    using namespace options;
    return std::make_tuple(inline_options("simulation", &S::simulation, "duration, dt, substeps, integrator"),
                           option("initial_error", &S::initial_error, finite(), "q(0) = q_d(0) - initial_error [rad]"),
                           option("trajectory", &S::trajectory, "the flange path"),
                           option("controller", &S::controller, "the joint-torque controller"),
                           option("model", &S::model, "the controller's model relative to the true arm"),
                           option("plant", &S::plant, "the true arm"),
                           option("noise", &S::noise, "measurement noise"));
  }
};

struct ArmTrackingResult {
  FeasibilityReport report;          // of the path on the true arm
  std::optional<sim::RunResult> run;  // none when the path has no joint reference (out of reach, IK failure)
};

// The true arm (`arm` with the plant's friction) and the controller's model of it.
ArmModel true_arm(const ArmModel& arm, const ArmTrackingOptions& options);
ArmModel believed_arm(const ArmModel& truth, const ArmTrackingOptions& options);

// Builds the joint reference on the loop's grid (its feasibility report), and
// runs when the reference is complete. Throws ModelError on bad options.
ArmTrackingResult run_arm_tracking(const ArmModel& arm, const ArmTrackingOptions& options);

// The true arm following a sampled joint reference (JointReference's second
// constructor) under `controller`'s law on the controller's `model`, from
// the reference's first sample: the identification's measured runs
// (python/mobman/identification/arm.py), whose sensors are the caller's, so
// the plant has no disturbance and no noise. The loop runs on the reference's
// grid (its t0 and dt; simulation.dt must equal it) for simulation.duration,
// at most the reference's length. Throws ModelError on bad options.
sim::RunResult run_arm_joint_tracking(const ArmModel& truth, const ArmModel& model, const JointReference& reference,
                                      const ArmControllerOptions& controller,
                                      const sim::SimulationOptions& simulation);

// The feasibility of a flange path sampled every dt over duration.
FeasibilityReport arm_path_feasibility(const ArmModel& arm, const ArmPathOptions& path, double duration, double dt);

}  // namespace mobman

namespace mobman::options {
template <>
struct EnumNames<ArmControllerKind> {
  static constexpr std::pair<ArmControllerKind, const char*> values[] = {
      {ArmControllerKind::kComputedTorque, "computed_torque"}, {ArmControllerKind::kPdGravity, "pd_gravity"}};
};
}  // namespace mobman::options
