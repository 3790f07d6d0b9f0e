#pragma once
// Rigid transform (rotation + translation) as 12 doubles: cheaper to compose
// than a 4x4 Eigen::Isometry3d and free of alignment requirements.
#include <cmath>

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

// Roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll) (URDF's rpy; the seed's
// Euler angles of (3.131), docs/seed-errata.md), pitch in [-pi/2, pi/2].
// Roll and pitch are read from M = Rz(yaw)^T R = Ry(pitch) Rx(roll), whose
// second row is (0, cos roll, -sin roll): exact near pitch = +-pi/2 too, where
// reading roll from R's third row (cos(pitch) times it) loses digits (1e-5
// rad on Baxter's wrist). At the singularity |pitch| = pi/2 only roll -/+ yaw
// is defined: yaw is 0 there.
inline Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& R) noexcept {
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const Eigen::Matrix3d M = Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
  return {std::atan2(-M(1, 2), M(1, 1)), std::atan2(-M(2, 0), M(0, 0)), yaw};
}

// R = Rz(yaw) Ry(pitch) Rx(roll) from rpy = [roll, pitch, yaw] (URDF's <origin rpy>).
inline Eigen::Matrix3d rotation_from_roll_pitch_yaw(const Eigen::Vector3d& rpy) noexcept {
  return (Eigen::AngleAxisd(rpy(2), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy(1), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy(0), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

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
