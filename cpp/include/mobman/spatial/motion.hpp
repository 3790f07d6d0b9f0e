#pragma once
// Spatial (6-D) motion and force vectors (Featherstone, "Rigid Body Dynamics
// Algorithms", ch. 2), in one layout everywhere: (linear, angular), the
// layout of Pinocchio and of the Jacobian rows (fwd.hpp). The link-frame
// recursions keep them as two 3-vectors so that nothing is a dense 6x6
// product unless it has to be:
//   Motion {v, w}: velocity of the frame origin and angular velocity (or the
//                  spatial acceleration {dv/dt - ..., dw/dt} in the same layout);
//   Force  {f, n}: force and moment about the frame origin.
// The world-frame algorithms use dense Vector6d in the same order.
// A Pose X is a child frame in its parent: p_parent = X.R p_child + X.p.
#include <Eigen/Core>

#include "mobman/fwd.hpp"
#include "mobman/spatial/pose.hpp"

namespace mobman::spatial {

using Eigen::Matrix3d;
using Eigen::Vector3d;

struct Motion {
  Vector3d v = Vector3d::Zero(), w = Vector3d::Zero();
};
struct Force {
  Vector3d f = Vector3d::Zero(), n = Vector3d::Zero();
  Force& operator+=(const Force& o) noexcept {
    f += o.f;
    n += o.n;
    return *this;
  }
};

inline Matrix3d skew(const Vector3d& a) noexcept {
  Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

// a x e_z: the cross product with a joint axis (local z).
inline Vector3d cross_z(const Vector3d& a) noexcept { return Vector3d(a.y(), -a.x(), 0.0); }

// Motion of the parent expressed in the child frame X (X: child in parent).
// (Dense 3x3 products on X.R: measured faster than products structured for
// placements about x, which the compiler does not vectorise.)
inline Motion to_child(const Pose& X, const Motion& m) noexcept {
  return Motion{X.R.transpose() * (m.v + m.w.cross(X.p)), X.R.transpose() * m.w};
}

// Force of the child expressed in the parent frame.
inline Force to_parent(const Pose& X, const Force& f) noexcept {
  Force out;
  out.f = X.R * f.f;
  out.n = X.R * f.n + X.p.cross(out.f);
  return out;
}

// Spatial force cross product v x* f.
inline Force cross(const Motion& v, const Force& f) noexcept {
  return Force{v.w.cross(f.f), v.w.cross(f.n) + v.v.cross(f.f)};
}

// ---- Dense 6-D vectors (Vector6d, fwd.hpp), used by the world-frame
// algorithms (Coriolis matrix, RNEA derivatives), which follow Pinocchio's.

// Motion cross product a x b (a, b motions).
inline Vector6d motion_cross(const Vector6d& a, const Vector6d& b) noexcept {
  Vector6d out;
  out.head<3>() = a.tail<3>().cross(b.head<3>()) + a.head<3>().cross(b.tail<3>());
  out.tail<3>() = a.tail<3>().cross(b.tail<3>());
  return out;
}

// Force cross product a x* f (a motion, f force).
inline Vector6d force_cross(const Vector6d& a, const Vector6d& f) noexcept {
  Vector6d out;
  out.head<3>() = a.tail<3>().cross(f.head<3>());
  out.tail<3>() = a.tail<3>().cross(f.tail<3>()) + a.head<3>().cross(f.head<3>());
  return out;
}

// The world-frame axis of a revolute joint whose (link) frame is F, as a
// motion: (p x z, z).
inline Vector6d joint_motion(const Pose& F) noexcept {
  Vector6d S;
  S.tail<3>() = F.R.col(2);
  S.head<3>() = F.p.cross(F.R.col(2));
  return S;
}

}  // namespace mobman::spatial
