#pragma once
// Rigid transform (rotation + translation) as 12 doubles: cheaper to compose
// than a 4x4 Eigen::Isometry3d and free of alignment requirements.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mobman {

struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // orientation of the child frame in the parent frame
  Eigen::Vector3d p = Eigen::Vector3d::Zero();      // origin of the child frame in the parent frame [m]

  static Pose identity() noexcept { return Pose{}; }

  Pose operator*(const Pose& b) const noexcept { return Pose{R * b.R, R * b.p + p}; }
  Eigen::Vector3d operator*(const Eigen::Vector3d& x) const noexcept { return R * x + p; }
  Pose inverse() const noexcept { return Pose{R.transpose(), -(R.transpose() * p)}; }

  Eigen::Matrix4d matrix() const noexcept {
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = R;
    T.topRightCorner<3, 1>() = p;
    return T;
  }
  static Pose from_matrix(const Eigen::Matrix4d& T) noexcept {
    return Pose{T.topLeftCorner<3, 3>(), T.topRightCorner<3, 1>()};
  }
};

// This pose followed by a rotation of angle q about the local z axis, computed
// from (cos q, sin q) with 6 multiplications: the joint step of every chain.
inline Pose rotate_z(const Pose& a, double c, double s) noexcept {
  Pose out;
  out.R.col(0) = c * a.R.col(0) + s * a.R.col(1);
  out.R.col(1) = c * a.R.col(1) - s * a.R.col(0);
  out.R.col(2) = a.R.col(2);
  out.p = a.p;
  return out;
}

// Standard (distal) Denavit-Hartenberg constant part: Tz(d) Tx(a) Rx(alpha).
inline Pose dh_offset(double d, double a, double alpha) noexcept {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Pose P;
  P.R << 1, 0, 0, 0, ca, -sa, 0, sa, ca;
  P.p << a, 0, d;
  return P;
}

}  // namespace mobman
