#pragma once
// The end-effector's pose error for whole-body control, in the world frame:
// [p_d - p; theta u] with theta u the rotation vector (angle-axis, theta in
// [0, pi]) of R_d R^T. The seed's (3.140) differences Euler angles, which are
// singular at pitch +-pi/2 (docs/seed-errata.md); the rotation vector is
// defined everywhere, and with the twist's angular rows xi_d' + K e drives it
// to zero: d(theta u)/dt = -K theta u + O(theta^2).
#include "mobman/fwd.hpp"
#include "mobman/spatial/pose.hpp"

namespace mobman {

Vector6d pose_error(const Pose& desired, const Pose& actual) noexcept;

}  // namespace mobman
