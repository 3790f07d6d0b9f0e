#include "mobman/control/whole_body/whole_body_resolver.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "mobman/base/skid_steer_kinematics.hpp"
#include "mobman/control/whole_body/pose_error.hpp"
#include "mobman/control/whole_body/qp_resolution.hpp"
#include "mobman/kinematics/whole_body_forward_kinematics.hpp"
#include "mobman/kinematics/whole_body_jacobian.hpp"
#include "mobman/math/gram_matrix.hpp"
#include "mobman/math/ldlt.hpp"
#include "mobman/math/lu.hpp"

namespace mobman {
namespace {

using TaskByInput = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxWholeBodyInputs, 6>;  // n x 6
using InputsByTwo = Eigen::Matrix<double, Eigen::Dynamic, 2, 0, kMaxWholeBodyInputs, 2>;  // n x 2

// The weighted right pseudo-inverse W^-1 J^T (J W^-1 J^T + lambda^2 I)^-1 as
// a solver of J eta = rhs: `w_inv` is diag(W^-1). factor() returns false when
// the 6 x 6 system is not numerically positive definite (a pivot of its
// L D L^T at or below 1e-24 of its trace: the Cholesky factor's 1e-12).
struct RightInverse {
  TaskByInput WJt;  // W^-1 J^T
  Ldlt<6> ldlt;
  // W = I, with the step's J J^T.
  bool factor(const WholeBodyJacobian& J, const Matrix6d& JJt, double lambda2) noexcept {
    WJt = J.transpose();
    return factor_system(JJt, lambda2);
  }
  bool factor(const WholeBodyJacobian& J, const WholeBodyInputs& w_inv, double lambda2) noexcept {
    WJt = w_inv.asDiagonal() * J.transpose();
    return factor_system(gram_matrix(J, w_inv), lambda2);
  }
  // (I - J^# J) S: the part of S's columns that does not move the task.
  template <class Columns>
  Columns projected(const WholeBodyJacobian& J, const Columns& S) const noexcept {
    Eigen::Matrix<double, 6, Columns::ColsAtCompileTime> Y = J * S;
    ldlt.solve_in_place(Y);
    return S - WJt * Y;
  }
  // J^# nu and (I - J^# J) s, from one two-column solve.
  void solve(const WholeBodyJacobian& J, const Vector6d& nu, const WholeBodyInputs& s, WholeBodyInputs& task,
             WholeBodyInputs& null) const noexcept {
    Eigen::Matrix<double, 6, 2> Y;
    Y.col(0) = nu;
    Y.col(1) = J * s;
    ldlt.solve_in_place(Y);
    task = WJt * Y.col(0);
    null = s - WJt * Y.col(1);
  }
  void solve(const Vector6d& rhs, WholeBodyInputs& eta) const noexcept { eta = WJt * ldlt.solve(rhs); }

 private:
  bool factor_system(Matrix6d A, double lambda2) noexcept {
    A.diagonal().array() += lambda2;
    return ldlt.compute(A) && ldlt.pivots().minCoeff() > 1e-24 * A.trace();
  }
};

// Maciejewski and Klein's damping: 0 above eps, growing to lambda_max at s = 0.
double damping_squared(double s, double eps, double lambda_max) noexcept {
  if (s >= eps) return 0.0;
  const double r = s / eps;
  return (1.0 - r * r) * lambda_max * lambda_max;
}

}  // namespace

double WholeBodyResolver::joint_weight(int i, double q) const noexcept {
  const JointLimits& l = model_.arm().joint(i).limits;
  if (!std::isfinite(l.lower) || !std::isfinite(l.upper)) return 1.0;
  const double up = std::max(l.upper - q, 1e-9), down = std::max(q - l.lower, 1e-9), range = l.upper - l.lower;
  // |dP/dq| of P = range^2 / (4 (q_max - q)(q - q_min)).
  return 1.0 + range * range * std::abs(up - down) / (4.0 * up * up * down * down);
}

void QpOptions::check(const std::string& where) const {
  if (!(damper_stop < damper_influence))
    options::refuse(options::key_of<QpOptions>(where, "damper_stop"),
                    "must be < damper_influence (" + format_value(damper_influence) + "), got " +
                        format_value(damper_stop));
}

WholeBodyResolver::WholeBodyResolver(const MobileManipulator& model, ResolverKind kind,
                                     const WholeBodyResolverOptions& options)
    : model_(model), kind_(kind), options_(options) {
  validate(options_, "options");
  manipulability_only_ = options_.objective;
  manipulability_only_.joint_limits = manipulability_only_.heading = manipulability_only_.obstacles = 0.0;
  arm_objective_ = manipulability_only_;
  arm_objective_.joint_limits = options_.objective.joint_limits;
  const int n = model_.input_size();
  rate_limits_.resize(n);
  rate_limits_(0) = model_.limits().base_speed;
  rate_limits_(1) = model_.limits().base_yaw_rate;
  rate_limits_.tail(model_.arm_dof()) = model_.arm().velocity_limits();
  partition_.resize(n);
  for (int i = 0; i < n; ++i) partition_(i) = i;
  if (kind_ == ResolverKind::kQp) qp_ = std::make_unique<QpResolution>(model_, options_.qp, options_.objective);
}

WholeBodyResolver::~WholeBodyResolver() = default;
WholeBodyResolver::WholeBodyResolver(WholeBodyResolver&&) noexcept = default;
WholeBodyResolver& WholeBodyResolver::operator=(WholeBodyResolver&&) noexcept = default;

Vector6d WholeBodyResolver::task_command(const VectorRef& q, const Pose& desired,
                                         const Vector6d& desired_twist) const noexcept {
  return task_command(pose_error(desired, whole_body_forward_kinematics(model_, q)), desired_twist);
}

Vector6d WholeBodyResolver::task_command(const Vector6d& error, const Vector6d& desired_twist) const noexcept {
  Vector6d nu = error;
  nu.head<3>() *= options_.position_gain;
  nu.tail<3>() *= options_.orientation_gain;
  return nu + desired_twist;
}

WholeBodyInputs WholeBodyResolver::bounded_secondary(WholeBodyInputs s) const noexcept {
  const double ratio = (s.array().abs() / rate_limits_.array()).maxCoeff();
  if (ratio > options_.null_space_share) s *= options_.null_space_share / ratio;
  return s;
}

double WholeBodyResolver::scale_into_limits(WholeBodyInputs& eta) const noexcept {
  double ratio = (eta.array().abs() / rate_limits_.array()).maxCoeff();
  const Eigen::Vector2d wheels = wheel_speeds(model_.base(), eta(0), eta(1));
  ratio = std::max(ratio, wheels.cwiseAbs().maxCoeff() / model_.limits().wheel_speed);
  if (!(ratio > 1.0)) return 1.0;
  eta /= ratio;
  return 1.0 / ratio;
}

const ResolverReport& WholeBodyResolver::step(const VectorRef& q, const Pose& desired, const Vector6d& desired_twist,
                                              WholeBodyInputs& eta) noexcept {
  WholeBodyJacobian Jn;
  Pose current;  // the end-effector, from the Jacobian's pass
  whole_body_jacobian(model_, q, Jn, current);
  report_ = ResolverReport{};
  report_.pose_error = pose_error(desired, current);
  const Vector6d nu = task_command(report_.pose_error, desired_twist);
  const Matrix6d JJt = gram_matrix(Jn);
  report_.min_singular_value = std::sqrt(std::max(0.0, smallest_eigenvalue_(JJt)));
  report_.singular = report_.min_singular_value < options_.singular_threshold;
  solve(Kinematics{q, current.p, Jn, JJt}, nu, eta);
  if (!eta.allFinite()) {  // non-finite inputs: stop rather than pass NaN on
    eta.setZero(model_.input_size());
    report_.solved = false;
  }
  if (kind_ != ResolverKind::kQp) report_.rate_scale = scale_into_limits(eta);
  return report_;
}

void WholeBodyResolver::solve(const Kinematics& at, const Vector6d& nu, WholeBodyInputs& eta) noexcept {
  const VectorRef& q = at.q;
  const WholeBodyJacobian& Jn = at.Jn;
  const int n = model_.input_size();
  const double alpha = options_.null_space_gain;
  const double dls2 =
      damping_squared(report_.min_singular_value, options_.singular_threshold, options_.max_damping);
  WholeBodyInputs w_inv = WholeBodyInputs::Ones(n), gradient, null;
  const bool weighted = kind_ == ResolverKind::kWpinv;
  RightInverse inv;
  const auto factor_with = [&](double lambda2) {
    return weighted ? inv.factor(Jn, w_inv, lambda2) : inv.factor(Jn, at.JJt, lambda2);
  };
  // Undamped where J J^T factors, the dls damping where it does not.
  const auto factor = [&](double lambda2) {
    if (factor_with(lambda2)) return;
    report_.damping = std::sqrt(std::max(dls2, options_.singular_threshold * options_.singular_threshold));
    factor_with(report_.damping * report_.damping);
  };
  switch (kind_) {
    case ResolverKind::kPinv:
    case ResolverKind::kProjectedGradient:
    case ResolverKind::kDls: {
      const SecondaryObjectiveOptions& H = kind_ == ResolverKind::kPinv ? manipulability_only_ : options_.objective;
      report_.objective = secondary_objective(model_, H, q, at.end_effector, Jn, gradient);
      if (kind_ == ResolverKind::kDls) report_.damping = std::sqrt(dls2);
      factor(report_.damping * report_.damping);
      inv.solve(Jn, nu, alpha * gradient, eta, null);
      eta += bounded_secondary(null);
      return;
    }
    case ResolverKind::kWpinv: {
      report_.objective = secondary_objective(model_, options_.objective, q, at.end_effector, Jn, gradient);
      w_inv(0) = w_inv(1) = 1.0 / options_.wpinv.base_weight;
      for (int i = 0; i < model_.arm_dof(); ++i) w_inv(2 + i) = 1.0 / joint_weight(i, q(3 + i));
      factor(0.0);
      inv.solve(Jn, nu, alpha * w_inv.cwiseProduct(gradient), eta, null);
      eta += bounded_secondary(null);
      return;
    }
    case ResolverKind::kPriority:
      task_priority(at, nu, eta);
      return;
    case ResolverKind::kReducedGradient:
      reduced_gradient(at, nu, eta);
      return;
    case ResolverKind::kQp: {
      report_.objective = secondary_objective(model_, options_.objective, q, at.end_effector, Jn, gradient);
      report_.solved = qp_->solve(q, at.end_effector, Jn, nu, eta, report_.iterations);
      if (report_.solved) return;
      // The dls solution within the limits, reported as not solved.
      report_.damping = std::sqrt(dls2);
      factor(dls2);
      inv.solve(nu, eta);
      report_.rate_scale = scale_into_limits(eta);
      return;
    }
  }
}

void WholeBodyResolver::task_priority(const Kinematics& at, const Vector6d& nu, WholeBodyInputs& eta) noexcept {
  const VectorRef& q = at.q;
  const WholeBodyJacobian& Jn = at.Jn;
  const int n = model_.input_size();
  RightInverse inv;
  if (!inv.factor(Jn, at.JJt, 0.0)) {
    report_.damping = options_.max_damping;
    inv.factor(Jn, at.JJt, report_.damping * report_.damping);
  }
  inv.solve(nu, eta);
  // The second level: heading and the nearest obstacle inside d_0, as rows
  // (an inactive row is zero, and so is its share of the step).
  const SecondaryObjectiveOptions& o = options_.objective;
  Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxWholeBodyInputs> J2 =
      Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxWholeBodyInputs>::Zero(2, n);
  Eigen::Vector2d nu2 = Eigen::Vector2d::Zero();
  WholeBodyRow row;
  if (options_.priority.heading_gain > 0) {
    const double phi = heading_angle(model_, q, at.end_effector, Jn, row);
    J2.row(0) = row;
    nu2(0) = -options_.priority.heading_gain * phi;
  }
  double nearest = o.obstacle_influence;
  for (int k = 0; k < o.obstacle_count() && options_.priority.obstacle_gain > 0; ++k) {
    const double d = obstacle_clearance(model_, o.obstacle(k), o.base_radius, q, row);
    if (d >= nearest) continue;
    nearest = d;
    J2.row(1) = row;
    nu2(1) = options_.priority.obstacle_gain * (o.obstacle_influence - d);
  }
  // J2 N1 (N1 = I - J^+ J, symmetric and idempotent) and its damped right inverse.
  const Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxWholeBodyInputs> J2N =
      inv.projected(Jn, InputsByTwo(J2.transpose())).transpose();
  Eigen::Matrix2d A = J2N * J2N.transpose();
  A.diagonal().array() += options_.priority.damping * options_.priority.damping;
  const Ldlt<2> second(A);  // positive definite: damping > 0 (its failure: a non-finite J_n)
  // The third level: alpha grad H of the arm's objective, without what would move level 2.
  WholeBodyInputs gradient;
  report_.objective = secondary_objective(model_, arm_objective_, q, at.end_effector, Jn, gradient);
  const WholeBodyInputs g = options_.null_space_gain * gradient;
  // z = (J2N)^# (nu2 - J2 eta) + (I - (J2N)^# J2N) g, in one solve.
  WholeBodyInputs z = g;
  if (second.ok()) z += J2N.transpose() * second.solve(nu2 - J2 * eta - J2N * g);
  eta += bounded_secondary(inv.projected(Jn, z));
}

void WholeBodyResolver::reduced_gradient(const Kinematics& at, const Vector6d& nu, WholeBodyInputs& eta) noexcept {
  const WholeBodyJacobian& Jn = at.Jn;
  const int n = model_.input_size(), nb = n - 6;
  const auto columns_of = [&](int first, int count, auto& out) {
    for (int k = 0; k < count; ++k) out.col(k) = Jn.col(partition_(first + k));
  };
  Matrix6d JA;
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxWholeBodyInputs> JB(6, nb);
  PartialPivLu<6> lu;
  Matrix6d JA_inverse = Matrix6d::Zero();
  // rcond(J_A), exact from its inverse (0 where J_A is singular).
  const auto factor_partition = [&] {
    columns_of(0, 6, JA);
    if (!lu.compute(JA)) return 0.0;
    JA_inverse = lu.inverse();
    return reciprocal_condition(JA, JA_inverse);
  };
  double rcond = factor_partition();
  if (!(rcond >= options_.rg.min_conditioning)) {
    // Pick the 6 most independent columns (column-pivoting QR's order).
    const Eigen::ColPivHouseholderQR<WholeBodyJacobian> qr(Jn);
    const auto& perm = qr.colsPermutation().indices();
    for (int i = 0; i < n; ++i) partition_(i) = perm(i);
    std::sort(partition_.data(), partition_.data() + 6);
    std::sort(partition_.data() + 6, partition_.data() + n);
    rcond = factor_partition();
  }
  columns_of(6, nb, JB);
  WholeBodyInputs gradient;
  report_.objective = secondary_objective(model_, options_.objective, at.q, at.end_effector, Jn, gradient);
  Vector6d gA;
  WholeBodyInputs gB(nb);
  for (int k = 0; k < 6; ++k) gA(k) = gradient(partition_(k));
  for (int k = 0; k < nb; ++k) gB(k) = gradient(partition_(6 + k));
  if (!(rcond > 1e-12)) {  // every 6 columns singular: the damped solution
    report_.damping = options_.max_damping;
    RightInverse inv;
    inv.factor(Jn, at.JJt, report_.damping * report_.damping);
    inv.solve(nu, eta);
    return;
  }
  // J_A^-1 J_B, then eta_B = alpha (g_B - (J_A^-1 J_B)^T g_A), eta_A = J_A^-1 (nu - J_B eta_B).
  const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxWholeBodyInputs> JAinvJB = JA_inverse * JB;
  WholeBodyInputs etaB = options_.null_space_gain * (gB - JAinvJB.transpose() * gA);
  double ratio = 0.0;
  for (int k = 0; k < nb; ++k) ratio = std::max(ratio, std::abs(etaB(k)) / rate_limits_(partition_(6 + k)));
  if (ratio > options_.null_space_share) etaB *= options_.null_space_share / ratio;
  const Vector6d etaA = JA_inverse * (nu - JB * etaB);
  eta.resize(n);
  for (int k = 0; k < 6; ++k) eta(partition_(k)) = etaA(k);
  for (int k = 0; k < nb; ++k) eta(partition_(6 + k)) = etaB(k);
}

}  // namespace mobman
