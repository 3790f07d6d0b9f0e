#include "mobman/model/arm_model.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "mobman/model/model_domain.hpp"

namespace mobman {
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw ModelError(field + ": " + what);
}

void require_finite(double v, const std::string& field) {
  if (!std::isfinite(v)) fail(field, "must be finite, got " + format_value(v));
}

// |v| <= bound (model_domain.hpp); NaN fails too.
void require_bounded(double v, double bound, const std::string& field, const char* unit) {
  if (!(std::abs(v) <= bound))
    fail(field, "|value| must be <= " + format_value(bound) + " " + unit + " (the model's domain), got " +
                    format_value(v));
}

// A limit that is +-inf ("unknown") or within +-bound.
void require_limit(double v, double bound, const std::string& field, const char* unit) {
  if (!std::isinf(v)) require_bounded(v, bound, field, unit);
}


// A model value, its bound (model_domain.hpp) and its unit, for the messages.
struct BoundedValue {
  const char* key;
  double value, bound;
  const char* unit;
};

void validate_limits(const JointLimits& L, const std::string& field) {
  if (std::isnan(L.lower) || std::isnan(L.upper)) fail(field + ".lower/upper", "must not be NaN");
  require_limit(L.lower, model_domain::kPosition, field + ".lower", "rad");
  require_limit(L.upper, model_domain::kPosition, field + ".upper", "rad");
  if (!(L.lower < L.upper))
    fail(field + ".lower", "must be < upper, got lower=" + format_value(L.lower) + " upper=" + format_value(L.upper));
  const BoundedValue positive[] = {{"velocity", L.velocity, model_domain::kVelocity, "rad/s"},
                               {"acceleration", L.acceleration, model_domain::kAcceleration, "rad/s^2"},
                               {"torque_peak", L.torque_peak, model_domain::kTorque, "N m"},
                               {"torque_nominal", L.torque_nominal, model_domain::kTorque, "N m"}};
  for (const auto& [key, v, bound, unit] : positive) {
    if (!(v > 0.0)) fail(field + "." + key, "must be > 0 (or +inf when unknown), got " + format_value(v));
    require_limit(v, bound, field + "." + key, unit);
  }
  if (L.torque_nominal > L.torque_peak)
    fail(field + ".torque_nominal",
         "must be <= torque_peak, got " + format_value(L.torque_nominal) + " > " + format_value(L.torque_peak));
}

void validate_friction(const JointFriction& F, const std::string& field) {
  const BoundedValue values[] = {{"viscous", F.viscous, model_domain::kViscous, "N m s/rad"},
                          {"coulomb", F.coulomb, model_domain::kTorque, "N m"},
                          {"static_friction", F.static_friction, model_domain::kTorque, "N m"},
                          {"stribeck_velocity", F.stribeck_velocity, model_domain::kVelocity, "rad/s"},
                          {"smoothing_velocity", F.smoothing_velocity, model_domain::kVelocity, "rad/s"}};
  for (const auto& [key, v, bound, unit] : values) {
    require_finite(v, field + "." + key);
    if (!(v >= 0.0)) fail(field + "." + key, "must be >= 0, got " + format_value(v));
    require_bounded(v, bound, field + "." + key, unit);
  }
  if (!(F.smoothing_velocity > 0.0))
    fail(field + ".smoothing_velocity", "must be > 0 rad/s (the smooth model divides by it), got " +
                                            format_value(F.smoothing_velocity));
}


std::string hex_byte(unsigned char c) {
  char out[5];
  std::snprintf(out, sizeof out, "0x%02x", c);
  return out;
}

// Each name must be unique among its kind (joints; links, the base and tip
// included), since URDF identifies joints and links by name. The tip may be
// the last joint's link itself (a sub-chain of a URDF ending at a moving link)
// when its frame is that link's URDF frame, whose origin is on the joint axis.
void validate_unique_names(const std::vector<Joint>& joints, const std::string& base_link,
                           const std::string& tip_link, const Pose& tip) {
  std::set<std::string> joint_names;
  std::map<std::string, std::string> link_owner{{base_link, "base_link"}};
  for (size_t i = 0; i < joints.size(); ++i) {
    const Joint& j = joints[i];
    const std::string f = "joints[" + std::to_string(i) + "]";
    if (!joint_names.insert(j.name).second) fail(f + ".name", "duplicate joint name '" + j.name + "'");
    const auto [it, fresh] = link_owner.emplace(j.link_name, f + ".link_name");
    if (!fresh) fail(f + ".link_name", "duplicate link name '" + j.link_name + "' (also " + it->second + ")");
  }
  if (tip_link == joints.back().link_name) {
    if (!(std::hypot(tip.p.x(), tip.p.y()) <= 1e-12))
      fail("tip_link", "'" + tip_link + "' is also the last joint's link, which needs the tip frame's origin on "
                       "that joint's axis (tip_placement x = y = 0)");
  } else if (const auto it = link_owner.find(tip_link); it != link_owner.end()) {
    fail("tip_link", "duplicate link name '" + tip_link + "' (also " + it->second + ")");
  }
}

}  // namespace

// Offset of the first byte of `s` that does not belong to well-formed UTF-8
// (s.size() when every byte does).
size_t utf8_valid_prefix(std::string_view s) noexcept {
  size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    // Length of the sequence and the range of its second byte (no overlongs,
    // no surrogates, nothing above U+10FFFF).
    size_t n = 0;
    unsigned char lo = 0x80, hi = 0xbf;
    if (c < 0x80) {
      n = 1;
    } else if (c >= 0xc2 && c <= 0xdf) {
      n = 2;
    } else if (c >= 0xe0 && c <= 0xef) {
      n = 3;
      if (c == 0xe0) lo = 0xa0;
      if (c == 0xed) hi = 0x9f;
    } else if (c >= 0xf0 && c <= 0xf4) {
      n = 4;
      if (c == 0xf0) lo = 0x90;
      if (c == 0xf4) hi = 0x8f;
    } else {
      return i;
    }
    if (i + n > s.size()) return i;
    for (size_t k = 1; k < n; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xbf)) return i;
    }
    i += n;
  }
  return s.size();
}

void validate_position(const Eigen::Vector3d& p, const std::string& field) {
  const char* axis[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    if (!(std::abs(p(k)) <= model_domain::kLength))
      fail(field, std::string("|") + axis[k] + "| must be <= " + format_value(model_domain::kLength) +
                      " m (the model's domain), got " + format_value(p(k)));
}

void validate_pose(const Pose& P, const std::string& field) {
  if (!P.R.allFinite() || !P.p.allFinite()) fail(field, "must be finite");
  validate_position(P.p, field + ".p");
  const double err = (P.R.transpose() * P.R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (err > 1e-9 || P.R.determinant() < 0.0)
    fail(field + ".rotation", "must be a proper rotation matrix (orthonormality error " + format_value(err) + ")");
}

void require_utf8(std::string_view s, const std::string& field) {
  const size_t bad = utf8_valid_prefix(s);
  if (bad < s.size())
    fail(field, "must be UTF-8 text, invalid byte " + hex_byte(static_cast<unsigned char>(s[bad])) + " at offset " +
                    std::to_string(bad));
}

void validate_name(const std::string& name, const std::string& field) {
  if (name.empty()) fail(field, "must not be empty");
  require_utf8(name, field);
  for (size_t k = 0; k < name.size(); ++k) {
    const auto c = static_cast<unsigned char>(name[k]);
    if (c < 0x20 || c == 0x7f)
      fail(field, "must not contain control characters, got " + hex_byte(c) + " at offset " + std::to_string(k));
  }
}

namespace {

void validate_mass_and_com(const Inertial& in, const std::string& field) {
  require_finite(in.mass, field + ".mass");
  if (!(in.mass > 0.0)) fail(field + ".mass", "must be > 0 kg, got " + format_value(in.mass));
  if (!(in.mass >= model_domain::kMassMin && in.mass <= model_domain::kMassMax))
    fail(field + ".mass", "must be within [" + format_value(model_domain::kMassMin) + ", " +
                              format_value(model_domain::kMassMax) + "] kg (the model's domain), got " +
                              format_value(in.mass));
  if (!in.com.allFinite()) fail(field + ".com", "must be finite");
  validate_position(in.com, field + ".com");
}

}  // namespace

void validate_inertial_part(const Inertial& in, const std::string& field) {
  if (!(in.inertia.array() == 0.0).all()) return validate_inertial(in, field);
  if (in.mass == 0.0) return;  // a frame without mass
  validate_mass_and_com(in, field);  // a point mass
}

void validate_inertial(const Inertial& in, const std::string& field) {
  validate_mass_and_com(in, field);
  const Eigen::Matrix3d& I = in.inertia;
  if (!I.allFinite()) fail(field + ".inertia", "must be finite");
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    fail(field + ".inertia", "must be symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d d = eig.eigenvalues();  // ascending
  if (!(d(0) > 0.0))
    fail(field + ".inertia", "must be positive definite, smallest principal moment " + format_value(d(0)) + " kg m^2");
  if (!(d(0) >= model_domain::kInertiaMin && d(2) <= model_domain::kInertiaMax))
    fail(field + ".inertia", "principal moments must be within [" + format_value(model_domain::kInertiaMin) + ", " +
                                 format_value(model_domain::kInertiaMax) + "] kg m^2 (the model's domain), got " +
                                 format_value(d(0)) + " to " + format_value(d(2)));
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
                   Pose tip_placement, ChainExtraction extraction)
    : name_(std::move(name)),
      base_link_(std::move(base_link)),
      tip_link_(std::move(tip_link)),
      joints_(std::move(joints)),
      tip_(tip_placement),
      extraction_(std::move(extraction)) {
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
  for (size_t i = 0; i < dh.size(); ++i) {
    const std::string f = "dh[" + std::to_string(i) + "]";
    require_bounded(dh[i].d, model_domain::kLength, f + ".d", "m");
    require_bounded(dh[i].a, model_domain::kLength, f + ".a", "m");
    require_bounded(dh[i].alpha, model_domain::kAngle, f + ".alpha", "rad");
    require_bounded(dh[i].theta_offset, model_domain::kAngle, f + ".theta_offset", "rad");
  }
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
  validate_name(name_, "name");
  validate_name(base_link_, "base_link");
  validate_name(tip_link_, "tip_link");
  for (int i = 0; i < dof(); ++i) {
    const Joint& j = joints_[static_cast<size_t>(i)];
    validate_name(j.name, "joints[" + std::to_string(i) + "].name");
    validate_name(j.link_name, "joints[" + std::to_string(i) + "].link_name");
    const std::string f = "joints[" + std::to_string(i) + "] (" + j.name + ")";
    validate_pose(j.placement, f + ".placement");
    validate_limits(j.limits, f + ".limits");
    validate_inertial(j.link, f + ".link");
    validate_friction(j.friction, f + ".friction");
  }
  validate_pose(tip_, "tip_placement");
  validate_pose(extraction_.base_in_root, "extraction.base_in_root");
  validate_unique_names(joints_, base_link_, tip_link_, tip_);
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
