#include "mobman/references/joint_reference.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "mobman/dynamics/friction.hpp"
#include "mobman/dynamics/rnea.hpp"
#include "mobman/kinematics/forward_kinematics.hpp"
#include "mobman/kinematics/jacobian.hpp"
#include "mobman/kinematics/jacobian_derivative.hpp"
#include "mobman/math/angles.hpp"
#include "mobman/sim/loop.hpp"

namespace mobman {
namespace {

using Matrix7d = Eigen::Matrix<double, 7, 7>;

// The 2 pi shift of a towards ref.
double towards(double a, double ref) noexcept { return ref + wrap_angle(a - ref); }

// dpsi/dq and qd^T H_psi qd by central differences of the closed-form arm angle.
void arm_angle_derivatives(const SrsIk& ik, const Vector7d& q, const Vector7d& qd, Vector7d& grad,
                           double& curvature) noexcept {
  constexpr double h1 = 1e-6, h2 = 1e-4;
  const double psi = ik.arm_angle(q);
  for (int i = 0; i < 7; ++i) {
    Vector7d a = q, b = q;
    a(i) += h1;
    b(i) -= h1;
    grad(i) = wrap_angle(ik.arm_angle(a) - ik.arm_angle(b)) / (2 * h1);
  }
  const double s = qd.norm();
  if (s == 0) {
    curvature = 0;
    return;
  }
  const Vector7d d = qd / s;
  const double fp = wrap_angle(ik.arm_angle(q + h2 * d) - psi), fm = wrap_angle(ik.arm_angle(q - h2 * d) - psi);
  curvature = s * s * (fp + fm) / (h2 * h2);
}

class Checker {
 public:
  Checker(const ArmModel& m, FeasibilityReport& r) : m_(m), r_(r) {}

  void add(const char* kind, int joint, double t, double value, double limit) {
    for (const LimitViolation& v : r_.violations)
      if (v.kind == kind && v.joint == joint) return;
    r_.violations.push_back({kind, joint, t, value, limit});
    r_.feasible = false;
  }

  void check(double t, const Vector7d& q, const Vector7d& qd, const Vector7d& qdd, const Vector7d& tau) {
    for (int i = 0; i < 7; ++i) {
      const JointLimits& L = m_.joint(i).limits;
      if (q(i) < L.lower - 1e-12) add("position", i, t, q(i), L.lower);
      if (q(i) > L.upper + 1e-12) add("position", i, t, q(i), L.upper);
      r_.max_velocity_ratio(i) = std::max(r_.max_velocity_ratio(i), std::abs(qd(i)) / L.velocity);
      r_.max_acceleration_ratio(i) = std::max(r_.max_acceleration_ratio(i), std::abs(qdd(i)) / L.acceleration);
      r_.max_torque_ratio(i) = std::max(r_.max_torque_ratio(i), std::abs(tau(i)) / L.torque_peak);
      if (std::abs(qd(i)) > L.velocity) add("velocity", i, t, qd(i), L.velocity);
      if (std::abs(qdd(i)) > L.acceleration) add("acceleration", i, t, qdd(i), L.acceleration);
      if (std::abs(tau(i)) > L.torque_peak) add("torque", i, t, tau(i), L.torque_peak);
    }
  }

 private:
  const ArmModel& m_;
  FeasibilityReport& r_;
};

}  // namespace

std::string LimitViolation::message() const {
  std::ostringstream s;
  s << kind;
  if (joint >= 0) s << " of joint " << joint + 1;
  s << " at t = " << time << " s: ";
  if (kind == "reach") s << "the flange pose is " << value << " m out of the arm's reach";
  else if (kind == "ik") s << "no IK solution inside the joint limits at the held arm angle";
  else if (kind == "singular") s << "augmented Jacobian singular (reciprocal condition " << value << ")";
  else if (kind == "position") s << value << " rad beyond the limit " << limit << " rad";
  else s << "|" << value << "| > " << limit << (kind == "velocity" ? " rad/s" : kind == "acceleration" ? " rad/s^2" : " N m");
  return s.str();
}

std::string FeasibilityReport::summary() const {
  if (feasible) return "feasible";
  std::string out = "infeasible:";
  if (max_out_of_reach > 0) out += " up to " + std::to_string(max_out_of_reach) + " m out of reach;";
  for (const LimitViolation& v : violations) out += "\n  " + v.message();
  return out;
}

JointReference::JointReference(const ArmModel& model, const CartesianPath& path, const JointReferenceOptions& o,
                               FeasibilityReport& report)
    : t0_(o.t0), dt_(o.dt) {
  require_seven_joints(model, "JointReference");
  path.validate();
  mobman::validate(o);  // t0, dt, steps: the grid's keys (the Python arguments)
  report = FeasibilityReport{};
  const SrsIk ik(model);
  Checker check(model, report);
  q_.reserve(static_cast<size_t>(o.steps));
  qd_.reserve(static_cast<size_t>(o.steps));
  qdd_.reserve(static_cast<size_t>(o.steps));
  p_.reserve(static_cast<size_t>(o.steps));
  SrsIkResult sol;
  Jacobian J;
  VectorJ tau, F;
  Vector7d prev;
  for (sim::StepCount k = 0; k < o.steps; ++k) {
    const double t = o.t0 + static_cast<double>(k) * o.dt;
    const Pose T{path.orientation, path.position(t)};
    if (!report.complete) {  // past a failure: only measure how far out of reach the path goes
      ik.ik(T, report.psi, sol);
      report.max_out_of_reach = std::max(report.max_out_of_reach, sol.out_of_reach);
      continue;
    }
    Vector7d q;
    if (k == 0) {
      double oor = 0;
      const IkStatus st = ik.ik_nearest(T, o.initial_guess, o.weights, q, &oor);
      if (st != IkStatus::kOk) {
        report.complete = false;
        report.max_out_of_reach = std::max(report.max_out_of_reach, oor);
        if (st == IkStatus::kNoSolutionInLimits) check.add("ik", -1, t, 0.0, 0.0);
        else check.add("reach", -1, t, oor, 0.0);
        continue;
      }
      report.psi = ik.arm_angle(q);
      report.branch = ik.branch(q);
    } else {
      ik.ik(T, report.psi, sol);
      if (sol.status != IkStatus::kOk) {
        report.complete = false;
        report.max_out_of_reach = std::max(report.max_out_of_reach, sol.out_of_reach);
        check.add("reach", -1, t, sol.out_of_reach, 0.0);
        continue;
      }
      q = sol.q[static_cast<size_t>(report.branch)];
      for (int i = 0; i < 7; ++i) q(i) = towards(q(i), prev(i));
    }
    prev = q;
    jacobian(model, q, J);
    Vector7d grad;
    double curv = 0;
    Matrix7d A;
    A.topRows<6>() = J;
    arm_angle_derivatives(ik, q, Vector7d::Zero(), grad, curv);
    A.row(6) = grad.transpose();
    const Eigen::PartialPivLU<Matrix7d> lu(A);
    const Eigen::Matrix<double, 7, 1> sv = Eigen::JacobiSVD<Matrix7d>(A).singularValues();
    const double rcond = sv(6) / sv(0);  // reciprocal 2-norm condition number
    if (!(rcond > 1e-9)) check.add("singular", -1, t, rcond, 1e-9);
    Vector7d b;
    b << path.velocity_at(t), Eigen::Vector3d::Zero(), 0.0;
    const Vector7d qd = lu.solve(b);
    arm_angle_derivatives(ik, q, qd, grad, curv);
    Vector7d c;
    c << path.acceleration(t), Eigen::Vector3d::Zero(), 0.0;
    c.head<6>() -= jacobian_derivative_times_velocity(model, q, qd);
    c(6) -= curv;
    const Vector7d qdd = lu.solve(c);
    rnea(model, q, qd, qdd, tau);
    friction(model, qd, F, FrictionModel::kSmooth);
    check.check(t, q, qd, qdd, Vector7d(tau + F));
    q_.push_back(q);
    qd_.push_back(qd);
    qdd_.push_back(qdd);
    p_.push_back(T.p);
  }
  report_ = report;
}

JointReference::JointReference(const ArmModel& model, const CartesianPath& path, const JointReferenceOptions& options)
    : JointReference(model, path, options, report_) {}

namespace {

void require_finite_samples(const std::vector<Vector7d>& x, const char* name, size_t steps) {
  if (x.size() != steps)
    throw ModelError(std::string(name) + ": " + std::to_string(x.size()) + " samples, q_d has " +
                     std::to_string(steps));
  for (size_t k = 0; k < x.size(); ++k)
    if (!x[k].allFinite()) throw ModelError(std::string(name) + ": sample " + std::to_string(k) + " is not finite");
}

}  // namespace

JointReference::JointReference(const ArmModel& model, double t0, double dt, std::vector<Vector7d> q_d,
                               std::vector<Vector7d> qd_d, std::vector<Vector7d> qdd_d)
    : t0_(t0), dt_(dt), q_(std::move(q_d)), qd_(std::move(qd_d)), qdd_(std::move(qdd_d)) {
  require_seven_joints(model, "JointReference");
  if (!std::isfinite(t0)) throw ModelError("t0: must be finite, got " + std::to_string(t0));
  if (!(dt > 0.0 && std::isfinite(dt))) throw ModelError("dt: must be finite and > 0, got " + std::to_string(dt));
  if (q_.empty()) throw ModelError("q_d: needs at least one sample");
  require_finite_samples(q_, "q_d", q_.size());
  require_finite_samples(qd_, "qd_d", q_.size());
  require_finite_samples(qdd_, "qdd_d", q_.size());
  Checker check(model, report_);
  VectorJ tau, F;
  p_.reserve(q_.size());
  for (size_t k = 0; k < q_.size(); ++k) {
    rnea(model, q_[k], qd_[k], qdd_[k], tau);
    friction(model, qd_[k], F, FrictionModel::kSmooth);
    check.check(t0 + static_cast<double>(k) * dt, q_[k], qd_[k], qdd_[k], Vector7d(tau + F));
    p_.push_back(forward_kinematics(model, q_[k]).p);
  }
}

JointReferenceOptions ArmPathOptions::on_grid(double t0, double dt, sim::StepCount steps) const {
  JointReferenceOptions o;
  o.t0 = t0;
  o.dt = dt;
  o.steps = steps;
  o.initial_guess = initial_guess;
  o.weights = ik_weights;
  return o;
}

ArmReferenceSample JointReference::sample(double t) const noexcept {
  ArmReferenceSample s;
  if (q_.empty()) return s;
  // Clamped in double: lround of a time far off the grid (or NaN) would not be a valid index.
  const double u = (t - t0_) / dt_, last = static_cast<double>(q_.size() - 1);
  const size_t i = u > 0 ? static_cast<size_t>(std::lround(std::min(u, last))) : 0;
  s.q = q_[i];
  s.qd = qd_[i];
  s.qdd = qdd_[i];
  s.position = p_[i];
  return s;
}

void JointReference::channels(sim::Log& log) const {
  log.add({{"q_d", 7}, {"qd_d", 7}, {"qdd_d", 7}, {"ee_desired", 3}});
}

void JointReference::record(sim::LogRow& row, const Sample& r) const noexcept {
  row.put(r.q, r.qd, r.qdd, r.position);
}

FeasibilityReport check_feasibility(const ArmModel& model, const CartesianPath& path,
                                    const JointReferenceOptions& options) {
  FeasibilityReport r;
  const JointReference ref(model, path, options, r);
  return r;
}

}  // namespace mobman
