#pragma once
// Redundancy resolution of the mobile manipulator (seed 3.139-3.140): at
// every control period, the input rates eta_d = [v, omega, qd_a] that move
// the end-effector along a desired pose. 9 inputs for 6 task coordinates
// leave 3 degrees of redundancy, spent on the secondary objective H of
// control/whole_body/secondary_objective.hpp. Every mode starts from the
// task's velocity command (3.140), with the pose error of pose_error.hpp,
//   nu = xi_d' + K e,     K = diag(k_p I3, k_o I3),
// and J_n of kinematics/whole_body_jacobian.hpp, J_n^+ = J^T (J J^T)^-1:
//   pinv      the seed's law (3.140): J_n^+ nu + (I - J_n^+ J_n) alpha grad m,
//             grad m the arm's manipulability gradient (the seed's "maximum
//             manipulability"); J_n is J_n(q_c) in both places (the errata).
//   wpinv     weighted least norm: min eta^T W eta, W = diag(w_b, w_b, w_1 .. w_n),
//             w_b = base_weight (the base's cost against a joint's) and
//             w_i = 1 + |dP/dq_i| with Chan and Dubey's joint-limit criterion
//             P = sum (q_max - q_min)^2 / (4 (q_max - q)(q - q_min)) (IEEE TRA
//             11(2), 1995): small corrections use the arm while its joints are
//             far from their limits; as a joint nears one its cost grows without
//             bound and the base takes over. Null space: alpha W^-1 grad H.
//   dls       damped least squares J^T (J J^T + lambda^2 I)^-1 nu + the same
//             null-space term, lambda^2 = (1 - (s/eps)^2) lambda_max^2 below the
//             threshold s < eps of the smallest singular value s, 0 above
//             (Maciejewski and Klein 1988): undamped away from singularities.
//   priority  two levels (Siciliano and Slotine 1991): the task, then the
//             heading of the base towards the end-effector (phi' = -k_h phi)
//             and the nearest obstacle inside its influence distance
//             (d' = k_d (d_0 - d)) in the task's null space, then alpha grad H
//             of manipulability and joint limits in what is left.
//   rg        reduced gradient (De Luca, Oriolo, Robuffo Giordano, ICRA 2006):
//             J_n = [J_A J_B] with J_A 6 x 6 nonsingular (columns picked by
//             column-pivoting QR, kept while rcond(J_A) >= rg.min_conditioning,
//             the 1-norm reciprocal condition number, exact: math/lu.hpp),
//             eta_B = alpha (grad_B H - (J_A^-1 J_B)^T grad_A H),
//             eta_A = J_A^-1 (nu - J_B eta_B).
//   pg        projected gradient (same paper): J_n^+ nu + (I - J_n^+ J_n) alpha grad H,
//             the seed's law with the whole objective H (pinv is pg with H = m).
//   qp        a quadratic program per period, after Haviland et al. (RA-L 2022):
//             control/whole_body/qp_resolution.hpp.
// The secondary (null-space) motion of every mode but qp is bounded to
// null_space_share of the rate limits, so that it cannot crowd out the task.
// Every mode but qp then scales eta_d uniformly (the direction kept) into the
// joint-rate, base-speed, yaw-rate and wheel-speed limits; the qp has them as
// constraints. Where J J^T is numerically singular (a pivot of its
// L D L^T, math/ldlt.hpp, at or below 1e-24 of its trace), the undamped
// modes use the dls damping instead and say so: a singular or unreachable
// task never gives NaN. step() is real-time safe (noexcept, no allocation;
// the qp's solver is allocated at construction).
#include <memory>

#include "mobman/control/whole_body/secondary_objective.hpp"
#include "mobman/math/smallest_eigenvalue.hpp"
#include "mobman/model/mobile_manipulator.hpp"
#include "mobman/options.hpp"
#include "mobman/spatial/pose.hpp"

namespace mobman {

enum class ResolverKind { kPinv, kWpinv, kDls, kPriority, kReducedGradient, kProjectedGradient, kQp };

struct WeightedPinvOptions {
  double base_weight = kUnset;  // w_b
  static auto fields() {
    return std::make_tuple(options::option("base_weight", &WeightedPinvOptions::base_weight, options::positive(),
                                           "w_b: the cost of base motion against a joint's far from its limits"));
  }
};

struct PriorityOptions {
  double heading_gain = kUnset;   // k_h [1/s]
  double obstacle_gain = kUnset;  // k_d [1/s]
  double damping = kUnset;        // lambda_2 of the second level's damped inverse
  static auto fields() {
    using S = PriorityOptions;
    using namespace options;
    return std::make_tuple(option("heading_gain", &S::heading_gain, non_negative(), "k_h of phi' = -k_h phi [1/s]"),
                           option("obstacle_gain", &S::obstacle_gain, non_negative(),
                                  "k_d of d' = k_d (d_0 - d) inside the influence distance [1/s]"),
                           option("damping", &S::damping, positive(), "damping of the second level's inverse"));
  }
};

struct ReducedGradientOptions {
  double min_conditioning = kUnset;  // re-pick the partition when rcond(J_A) falls below this
  static auto fields() {
    return std::make_tuple(options::option("min_conditioning", &ReducedGradientOptions::min_conditioning,
                                           options::open_between(0.0, 1.0),
                                           "rcond(J_A) below which the partition is chosen again"));
  }
};

struct QpOptions {
  double base_weight = kUnset;      // cost of v^2 and omega^2
  double arm_weight = kUnset;       // cost of qd_i^2
  double slack_weight = kUnset;     // cost of the task slack delta^2
  double slack_limit = kUnset;      // |delta_i| bound
  double damper_influence = kUnset; // rho_i [rad]: joint-limit damper active within this of a limit
  double damper_stop = kUnset;      // rho_s [rad]: the damper's rate bound reaches 0 at this distance
  double damper_gain = kUnset;      // xi [rad/s]
  double obstacle_stop = kUnset;    // d_s [m]: the base may not approach an obstacle closer than this
  double obstacle_gain = kUnset;    // xi_d [m/s]: the obstacle damper's approach-speed bound at d_0
  double manipulability_gain = kUnset;  // linear cost -k_m grad m
  double heading_gain = kUnset;         // linear cost -k_h phi on omega
  int max_iterations = 0;
  double tolerance = kUnset;        // ProxQP's eps_abs
  static auto fields() {
    using S = QpOptions;
    using namespace options;
    return std::make_tuple(
        option("base_weight", &S::base_weight, positive(), "cost of v^2, omega^2"),
        option("arm_weight", &S::arm_weight, positive(), "cost of qd_i^2"),
        option("slack_weight", &S::slack_weight, positive(), "cost of the task slack delta^2"),
        option("slack_limit", &S::slack_limit, positive(), "bound of every slack entry"),
        option("damper_influence", &S::damper_influence, positive(), "rho_i: distance to a joint limit where its damper starts [rad]"),
        option("damper_stop", &S::damper_stop, non_negative(), "rho_s: distance where the damper stops the joint [rad]"),
        option("damper_gain", &S::damper_gain, positive(), "xi: the damper's rate bound at rho_i [rad/s]"),
        option("obstacle_stop", &S::obstacle_stop, non_negative(), "d_s: least clearance from an obstacle [m]"),
        option("obstacle_gain", &S::obstacle_gain, positive(), "xi_d: the obstacle damper's approach-speed bound at d_0 [m/s]"),
        option("manipulability_gain", &S::manipulability_gain, non_negative(), "k_m of the linear cost -k_m grad m"),
        option("heading_gain", &S::heading_gain, non_negative(), "k_h of the linear cost -k_h phi on omega"),
        option("max_iterations", &S::max_iterations, between(1, 100000), "ProxQP iterations per period"),
        option("tolerance", &S::tolerance, positive(), "ProxQP's absolute tolerance eps_abs"));
  }
  void check(const std::string& where) const;
};

struct WholeBodyResolverOptions {
  double position_gain = kUnset;     // k_p [1/s]
  double orientation_gain = kUnset;  // k_o [1/s]
  double null_space_gain = kUnset;   // alpha
  double null_space_share = kUnset;  // the largest share of a rate limit the secondary motion may take
  double singular_threshold = kUnset;  // eps: smallest singular value of J_n below which the task is near-singular
  double max_damping = kUnset;         // lambda_max
  SecondaryObjectiveOptions objective;
  WeightedPinvOptions wpinv;
  PriorityOptions priority;
  ReducedGradientOptions rg;
  QpOptions qp;
  static auto fields() {
    using S = WholeBodyResolverOptions;
    using namespace options;
    return std::make_tuple(
        option("position_gain", &S::position_gain, non_negative(), "k_p of nu = xi_d' + K e [1/s]"),
        option("orientation_gain", &S::orientation_gain, non_negative(), "k_o of nu = xi_d' + K e [1/s]"),
        option("null_space_gain", &S::null_space_gain, non_negative(), "alpha of the null-space gradient step"),
        option("null_space_share", &S::null_space_share, options::Domain{0.0, 1.0, true, false},
               "largest share of any rate limit the secondary (null-space) motion may take"),
        option("singular_threshold", &S::singular_threshold, positive(),
               "eps: J_n's smallest singular value below which the task is near-singular (damped in dls)"),
        option("max_damping", &S::max_damping, positive(), "lambda_max of the damped least squares"),
        option("objective", &S::objective, "the secondary objective H"),
        option("wpinv", &S::wpinv, "the weighted pseudo-inverse"), option("priority", &S::priority, "task priority"),
        option("rg", &S::rg, "reduced gradient"), option("qp", &S::qp, "the quadratic program"));
  }
};

// What a step found, for the log and the run's report.
struct ResolverReport {
  double min_singular_value = 0.0;  // of J_n
  double damping = 0.0;             // lambda used (0: undamped)
  double rate_scale = 1.0;          // the uniform factor that kept eta_d within its limits (<= 1)
  double objective = 0.0;           // H(q)
  bool singular = false;            // min_singular_value < singular_threshold
  bool solved = true;               // qp: ProxQP converged (else the dls solution was used)
  int iterations = 0;               // qp: ProxQP's iterations
  Vector6d pose_error = Vector6d::Zero();  // e at q (pose_error.hpp: position [m], rotation vector [rad], world)
};

class QpResolution;

class WholeBodyResolver {
 public:
  // Validates the options (ModelError naming options.<key>); keeps a copy of
  // the model. The qp's solver is allocated here.
  WholeBodyResolver(const MobileManipulator& model, ResolverKind kind, const WholeBodyResolverOptions& options);
  ~WholeBodyResolver();
  WholeBodyResolver(WholeBodyResolver&&) noexcept;
  WholeBodyResolver& operator=(WholeBodyResolver&&) noexcept;

  // eta_d for the configuration q (3 + dof), the desired end-effector pose
  // in the world and its twist [v; w] (world frame, the rows of J_n).
  const ResolverReport& step(const VectorRef& q, const Pose& desired, const Vector6d& desired_twist,
                             WholeBodyInputs& eta) noexcept;

  // The velocity command nu = xi_d' + K e at q.
  Vector6d task_command(const VectorRef& q, const Pose& desired, const Vector6d& desired_twist) const noexcept;
  // The same from the pose error e.
  Vector6d task_command(const Vector6d& error, const Vector6d& desired_twist) const noexcept;

  // eta scaled uniformly into the rate limits (returns the factor, <= 1).
  double scale_into_limits(WholeBodyInputs& eta) const noexcept;
  // A secondary motion s scaled uniformly so that no entry takes more than
  // null_space_share of its rate limit: the task keeps the rest.
  WholeBodyInputs bounded_secondary(WholeBodyInputs s) const noexcept;
  // wpinv's weight of joint i at angle q: 1 + |dP/dq_i| (Chan and Dubey).
  double joint_weight(int i, double q) const noexcept;

  ResolverKind kind() const noexcept { return kind_; }
  const MobileManipulator& model() const noexcept { return model_; }
  const WholeBodyResolverOptions& options() const noexcept { return options_; }
  const ResolverReport& report() const noexcept { return report_; }
  // The partition of rg (the columns of J_A, then J_B), for tests.
  const Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxWholeBodyInputs, 1>& partition() const noexcept { return partition_; }

 private:
  // What step() computes once at q, for every mode: the end-effector's
  // position in the world, J_n and J_n J_n^T (the singularity report's, and
  // the unweighted modes' system).
  struct Kinematics {
    const VectorRef& q;
    const Eigen::Vector3d& end_effector;
    const WholeBodyJacobian& Jn;
    const Matrix6d& JJt;
  };
  void solve(const Kinematics& k, const Vector6d& nu, WholeBodyInputs& eta) noexcept;
  void reduced_gradient(const Kinematics& k, const Vector6d& nu, WholeBodyInputs& eta) noexcept;
  void task_priority(const Kinematics& k, const Vector6d& nu, WholeBodyInputs& eta) noexcept;

  MobileManipulator model_;
  ResolverKind kind_;
  WholeBodyResolverOptions options_;
  SecondaryObjectiveOptions manipulability_only_, arm_objective_;  // pinv's H = m; priority's last level
  WholeBodyInputs rate_limits_;
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxWholeBodyInputs, 1> partition_;
  std::unique_ptr<QpResolution> qp_;
  SmallestEigenvalue smallest_eigenvalue_;  // of J_n J_n^T, warm-started from the last period
  ResolverReport report_;
};

}  // namespace mobman

namespace mobman::options {
template <>
struct EnumNames<ResolverKind> {
  static constexpr std::pair<ResolverKind, const char*> values[] = {
      {ResolverKind::kPinv, "pinv"},   {ResolverKind::kWpinv, "wpinv"},
      {ResolverKind::kDls, "dls"},     {ResolverKind::kPriority, "priority"},
      {ResolverKind::kReducedGradient, "rg"}, {ResolverKind::kProjectedGradient, "pg"},
      {ResolverKind::kQp, "qp"}};
};
}  // namespace mobman::options
