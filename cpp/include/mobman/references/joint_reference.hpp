#pragma once
// Joint-space reference of the arm for a Cartesian flange path
// (references/cartesian_path.hpp), precomputed on the loop's time grid at
// configuration time and sampled in the loop without allocation (the
// Reference concept of sim/loop.hpp), with its feasibility report.
//
// Redundancy (7 joints, 6 task coordinates): the arm angle psi (seed 3.6-3.8,
// kinematics/ik_srs.hpp) is held at its initial value psi_0 and the IK branch
// is kept fixed, so that q_d(t) = IK(T(t), psi_0, branch) is a smooth
// function of t:
//  - q_d(t_0): ik_nearest to a guess (the solution inside the limits nearest
//    to it); psi_0 = arm_angle(q_d(t_0)), branch = branch(q_d(t_0));
//  - q_d(t_k): the closed-form ik at (T(t_k), psi_0) on that branch, each joint
//    shifted by 2 pi towards q_d(t_{k-1}) (continuity);
//  - qd_d, qdd_d from the analytic derivatives of the path through the
//    augmented Jacobian A = [J(q); dpsi/dq] (7 x 7: the nullspace component is
//    the one that keeps psi constant):
//      A qd_d  = [pdot_d; 0; 0]                                    (omega_d = 0)
//      A qdd_d = [pddot_d; 0; 0] - [Jdot qd_d; qd_d^T H_psi qd_d]
//    i.e. qd_d = J^+ xdot_d plus the nullspace motion that holds psi, and
//    qdd_d = J^+ (xddot_d - Jdot qd_d) likewise. Jdot qd_d is analytic
//    (kinematics/jacobian_derivative.hpp); dpsi/dq and qd^T H_psi qd are central
//    differences of the closed-form arm_angle(q) (steps 1e-6 and 1e-4 rad: an
//    analytic function, not samples; errors ~1e-10 and ~1e-8 relative).
//    Nothing is differenced in time.
//
// Feasibility (Tables 2.2-2.3, data/lwa3.toml): reach (IK out of reach [m]),
// joint position, velocity, acceleration limits of the model, torque =
// rnea(q_d, qd_d, qdd_d) + F(qd_d) against the peak torques, and the augmented
// Jacobian's conditioning (singular: reciprocal condition < 1e-9). Per kind
// and joint the FIRST violation is reported (time, value, limit). If the path
// leaves the reach, the reference stops there (it cannot be simulated) and
// the report gives the largest out-of-reach distance over the whole path.
#include <string>
#include <vector>

#include "mobman/control/arm/joint_gains.hpp"
#include "mobman/model/parameter_check.hpp"
#include "mobman/options.hpp"
#include "mobman/kinematics/ik_srs.hpp"
#include "mobman/references/cartesian_path.hpp"
#include "mobman/sim/log.hpp"
#include "mobman/sim/loop.hpp"

namespace mobman {

struct LimitViolation {
  std::string kind;   // "reach", "ik", "singular", "position", "velocity", "acceleration", "torque"
  int joint = -1;     // 0-based joint index; -1 for reach, ik and singular
  double time = 0.0;  // first time the limit is exceeded [s]
  double value = 0.0; // the value there (reach, ik: out-of-reach distance [m]; singular: reciprocal condition)
  double limit = 0.0; // the limit it exceeds
  std::string message() const;
};

struct FeasibilityReport {
  bool feasible = true;
  bool complete = true;               // every sample has a joint reference (false: reach or IK failure)
  std::vector<LimitViolation> violations;
  double max_out_of_reach = 0.0;      // [m], over the whole path
  Vector7d max_velocity_ratio = Vector7d::Zero();      // max |qd_d| / limit per joint
  Vector7d max_acceleration_ratio = Vector7d::Zero();  // max |qdd_d| / limit
  Vector7d max_torque_ratio = Vector7d::Zero();        // max |tau_d| / peak
  double psi = 0.0;                   // the arm angle held [rad]
  int branch = 0;                     // the IK branch held
  std::string summary() const;        // "feasible" or the first violations, one per line
};

struct JointReferenceOptions {
  double t0 = 0.0;
  double dt = kUnset;  // grid step [s] = the loop's control period
  sim::StepCount steps = 1;  // samples t0 + k dt, k = 0 .. steps - 1 (sim::step_domain())
  Vector7d initial_guess = Vector7d::Zero();  // for ik_nearest at t0
  Vector7d weights = Vector7d::Ones();        // ik_nearest's joint weights
  // The grid's keys as the loop's (sim::LoopSettings) declares them.
  static auto fields() {
    using S = JointReferenceOptions;
    using namespace options;
    return std::make_tuple(option("t0", &S::t0, declared_domain<sim::LoopSettings>("t0"), "first sample [s]"),
                           option("dt", &S::dt, declared_domain<sim::LoopSettings>("dt"), "grid step [s]"),
                           option("steps", &S::steps, declared_domain<sim::LoopSettings>("steps"), "samples"),
                           option("initial_guess", &S::initial_guess,
                                  between(-model_domain::kPosition, model_domain::kPosition),
                                  "ik_nearest's start at t0 [rad]"),
                           option("ik_weights", &S::weights, non_negative(), "ik_nearest's joint weights"));
  }
};

// The [trajectory] table of an arm experiment: the flange path and the IK
// start of its joint reference (the grid comes from the loop).
struct ArmPathOptions {
  CartesianPathOptions path;
  Vector7d initial_guess = Vector7d::Constant(kUnset);  // [rad] ik_nearest's start at t0
  Vector7d ik_weights = Vector7d::Constant(kUnset);     // ik_nearest's joint weights
  static auto fields() {
    using S = ArmPathOptions;
    using namespace options;
    return std::make_tuple(inline_options("path", &S::path, "the flange path"),
                           option("initial_guess", &S::initial_guess, declared_domain<JointReferenceOptions>("initial_guess"),
                                  "ik_nearest's start at t0 [rad]"),
                           option("ik_weights", &S::ik_weights, declared_domain<JointReferenceOptions>("ik_weights"),
                                  "ik_nearest's joint weights"));
  }
  // The reference options on the grid of `loop` (t0, dt, steps).
  JointReferenceOptions on_grid(double t0, double dt, sim::StepCount steps) const;
};

class JointReference {
 public:
  using Sample = ArmReferenceSample;

  // Builds the reference and fills `report`. Throws ModelError on bad
  // options or a model that is not a 7-joint SRS arm; an infeasible path is
  // not an error (see report.complete / report.feasible).
  JointReference(const ArmModel& model, const CartesianPath& path, const JointReferenceOptions& options,
                 FeasibilityReport& report);
  // The same, keeping the report (report()).
  JointReference(const ArmModel& model, const CartesianPath& path, const JointReferenceOptions& options);
  // A reference given by its samples on the grid t0 + k dt (an exciting
  // trajectory of the identification, a recorded motion): q_d, qd_d, qdd_d of
  // equal length >= 1, every value finite; the flange position by the FK of
  // `model`, the report's joint position, velocity, acceleration and torque
  // limits as above (reach and conditioning belong to a path). Throws
  // ModelError (naming q_d, qd_d, qdd_d, t0 or dt) on bad samples.
  JointReference(const ArmModel& model, double t0, double dt, std::vector<Vector7d> q_d,
                 std::vector<Vector7d> qd_d, std::vector<Vector7d> qdd_d);
  const FeasibilityReport& report() const noexcept { return report_; }

  // The grid sample nearest to t (clamped to the grid). noexcept, no allocation.
  Sample sample(double t) const noexcept;
  // Channels: q_d, qd_d, qdd_d [rad, rad/s, rad/s^2]; ee_desired (the path's
  // flange position, base frame) [m].
  void channels(sim::Log& log) const;
  void record(sim::LogRow& row, const Sample& r) const noexcept;
  sim::StepCount steps() const noexcept { return static_cast<sim::StepCount>(q_.size()); }
  double t0() const noexcept { return t0_; }
  double dt() const noexcept { return dt_; }
  const std::vector<Vector7d>& q() const noexcept { return q_; }
  const std::vector<Vector7d>& qd() const noexcept { return qd_; }
  const std::vector<Vector7d>& qdd() const noexcept { return qdd_; }

 private:
  double t0_ = 0.0, dt_ = 1e-3;
  std::vector<Vector7d> q_, qd_, qdd_;
  std::vector<Eigen::Vector3d> p_;
  FeasibilityReport report_;
};

// Feasibility only (no reference kept).
FeasibilityReport check_feasibility(const ArmModel& model, const CartesianPath& path,
                                    const JointReferenceOptions& options);

}  // namespace mobman
