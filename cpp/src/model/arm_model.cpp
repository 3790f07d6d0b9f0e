#include "mobman/model/arm_model.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

namespace mobman {
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw ModelError(field + ": " + what);
}

void require_finite(double v, const std::string& field) {
  if (!std::isfinite(v)) fail(field, "must be finite, got " + format_value(v));
}

void require_pose(const Pose& P, const std::string& field) {
  if (!P.R.allFinite() || !P.p.allFinite()) fail(field, "must be finite");
  const double err = (P.R.transpose() * P.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (err > 1e-9 || P.R.determinant() < 0.0)
    fail(field + ".rotation", "must be a proper rotation matrix (orthonormality error " + format_value(err) + ")");
}

void validate_limits(const JointLimits& L, const std::string& field) {
  if (std::isnan(L.lower) || std::isnan(L.upper)) fail(field + ".lower/upper", "must not be NaN");
  if (!(L.lower < L.upper))
    fail(field + ".lower", "must be < upper, got lower=" + format_value(L.lower) + " upper=" + format_value(L.upper));
  const std::pair<const char*, double> positive[] = {{"velocity", L.velocity},
                                                     {"acceleration", L.acceleration},
                                                     {"torque_peak", L.torque_peak},
                                                     {"torque_nominal", L.torque_nominal}};
  for (const auto& [key, v] : positive)
    if (!(v > 0.0)) fail(field + "." + key, "must be > 0 (or +inf when unknown), got " + format_value(v));
  if (L.torque_nominal > L.torque_peak)
    fail(field + ".torque_nominal",
         "must be <= torque_peak, got " + format_value(L.torque_nominal) + " > " + format_value(L.torque_peak));
}

void validate_friction(const JointFriction& F, const std::string& field) {
  const std::pair<const char*, double> values[] = {{"viscous", F.viscous},
                                                   {"coulomb", F.coulomb},
                                                   {"static_friction", F.static_friction},
                                                   {"stribeck_velocity", F.stribeck_velocity},
                                                   {"smoothing_velocity", F.smoothing_velocity}};
  for (const auto& [key, v] : values) {
    require_finite(v, field + "." + key);
    if (!(v >= 0.0)) fail(field + "." + key, "must be >= 0, got " + format_value(v));
  }
  if (!(F.smoothing_velocity > 0.0))
    fail(field + ".smoothing_velocity", "must be > 0 rad/s (the smooth model divides by it), got " +
                                            format_value(F.smoothing_velocity));
}

}  // namespace

void validate_inertial(const Inertial& in, const std::string& field) {
  require_finite(in.mass, field + ".mass");
  if (!(in.mass > 0.0)) fail(field + ".mass", "must be > 0 kg, got " + format_value(in.mass));
  if (!in.com.allFinite()) fail(field + ".com", "must be finite");
  const Eigen::Matrix3d& I = in.inertia;
  if (!I.allFinite()) fail(field + ".inertia", "must be finite");
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    fail(field + ".inertia", "must be symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d d = eig.eigenvalues();  // ascending
  if (!(d(0) > 0.0))
    fail(field + ".inertia", "must be positive definite, smallest principal moment " + format_value(d(0)) + " kg m^2");
  // Triangle inequality on principal moments: the largest must not exceed the
  // sum of the other two (a physical mass distribution), with rounding slack.
  if (d(2) > (d(0) + d(1)) * (1.0 + 1e-12))
    fail(field + ".inertia", "violates the triangle inequality: principal moments " + format_value(d(0)) + ", " +
                                 format_value(d(1)) + ", " + format_value(d(2)) + " (largest must be <= sum of the others)");
}

Inertial solid_cylinder(double mass, double diameter, double length, const Eigen::Vector3d& com) {
  const double r2 = 0.25 * diameter * diameter;
  Inertial in;
  in.mass = mass;
  in.com = com;
  const double ixx = mass * (3.0 * r2 + length * length) / 12.0;
  in.inertia = Eigen::Vector3d(ixx, ixx, 0.5 * mass * r2).asDiagonal();
  return in;
}

Inertial combine(const Inertial& a, const Inertial& b) {
  Inertial out;
  out.mass = a.mass + b.mass;
  if (out.mass <= 0.0) return out;
  out.com = (a.mass * a.com + b.mass * b.com) / out.mass;
  auto shifted = [&](const Inertial& x) {
    const Eigen::Vector3d r = x.com - out.com;
    return Eigen::Matrix3d(x.inertia + x.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose()));
  };
  out.inertia = shifted(a) + shifted(b);
  return out;
}

Inertial transform(const Inertial& in, const Pose& X) {
  Inertial out;
  out.mass = in.mass;
  out.com = X * in.com;
  out.inertia = X.R * in.inertia * X.R.transpose();
  return out;
}

ArmModel::ArmModel(std::string name, std::string base_link, std::string tip_link, std::vector<Joint> joints,
                   Pose tip_placement)
    : name_(std::move(name)),
      base_link_(std::move(base_link)),
      tip_link_(std::move(tip_link)),
      joints_(std::move(joints)),
      tip_(tip_placement) {
  validate();
  for (const Joint& j : joints_) {
    total_mass_ += j.link.mass;
    link_inertia_.push_back(body_inertia(j.link));
  }
  auto about_x = [](const Pose& P) {
    return P.R(0, 0) == 1.0 && P.R(1, 0) == 0.0 && P.R(2, 0) == 0.0 && P.R(0, 1) == 0.0 && P.R(0, 2) == 0.0;
  };
  placements_rotate_about_x_ = about_x(tip_);
  for (const Joint& j : joints_) placements_rotate_about_x_ = placements_rotate_about_x_ && about_x(j.placement);
}

ArmModel ArmModel::from_dh(std::string name, const std::vector<DHRow>& dh, std::vector<Joint> joints,
                           std::string base_link, std::string tip_link) {
  if (dh.size() != joints.size())
    throw ModelError("dh: needs one row per joint, got " + std::to_string(dh.size()) + " rows for " +
                     std::to_string(joints.size()) + " joints");
  if (dh.empty()) throw ModelError("dh: the chain needs at least one joint");
  for (size_t i = 0; i < dh.size(); ++i)
    for (double v : {dh[i].d, dh[i].a, dh[i].alpha, dh[i].theta_offset})
      require_finite(v, "dh[" + std::to_string(i) + "]");
  // Theta offsets are folded into the placements, so the link-frame
  // convention (rotation about z of the joint frame) is unchanged.
  // P_0 = Rz(offset_1); P_i = Tz(d_i)Tx(a_i)Rx(alpha_i) Rz(offset_{i+1}); tip = last offset.
  auto offset_rot = [&](size_t i) {
    Pose r;
    r.R = Eigen::AngleAxisd(dh[i].theta_offset, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return r;
  };
  joints[0].placement = offset_rot(0);
  for (size_t i = 1; i < dh.size(); ++i)
    joints[i].placement = dh_offset(dh[i - 1].d, dh[i - 1].a, dh[i - 1].alpha) * offset_rot(i);
  const DHRow& last = dh.back();
  ArmModel m(std::move(name), std::move(base_link), std::move(tip_link), std::move(joints),
             dh_offset(last.d, last.a, last.alpha));
  m.dh_ = dh;
  return m;
}

void ArmModel::validate() const {
  if (joints_.empty()) throw ModelError("joints: the chain needs at least one joint");
  if (dof() > kMaxDof)
    throw ModelError("joints: at most " + std::to_string(kMaxDof) + " joints are supported, got " +
                     std::to_string(dof()));
  for (int i = 0; i < dof(); ++i) {
    const Joint& j = joints_[static_cast<size_t>(i)];
    const std::string f = "joints[" + std::to_string(i) + "] (" + j.name + ")";
    require_pose(j.placement, f + ".placement");
    validate_limits(j.limits, f + ".limits");
    validate_inertial(j.link, f + ".link");
    validate_friction(j.friction, f + ".friction");
  }
  require_pose(tip_, "tip_placement");
}

double ArmModel::stretched_reach() const noexcept {
  double r = tip_.p.norm();
  for (int i = 1; i < dof(); ++i) r += joint(i).placement.p.norm();
  return r;
}

#define MOBMAN_LIMIT_VECTOR(fn, field)                      \
  VectorJ ArmModel::fn() const {                            \
    VectorJ v(dof());                                       \
    for (int i = 0; i < dof(); ++i) v(i) = joint(i).limits.field; \
    return v;                                               \
  }
MOBMAN_LIMIT_VECTOR(lower_limits, lower)
MOBMAN_LIMIT_VECTOR(upper_limits, upper)
MOBMAN_LIMIT_VECTOR(velocity_limits, velocity)
MOBMAN_LIMIT_VECTOR(acceleration_limits, acceleration)
MOBMAN_LIMIT_VECTOR(torque_limits, torque_peak)
MOBMAN_LIMIT_VECTOR(nominal_torque_limits, torque_nominal)
#undef MOBMAN_LIMIT_VECTOR

}  // namespace mobman
