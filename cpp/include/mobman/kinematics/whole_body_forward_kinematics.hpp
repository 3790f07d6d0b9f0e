#pragma once
// Forward kinematics of the mobile manipulator (seed 3.131-3.133): the
// end-effector (the arm's flange) in the world, xi = f(q_b, q_a). Frames and
// coordinates: model/mobile_manipulator.hpp. Hot path: no allocation,
// noexcept; q has model.configuration_size() entries (checked at the Python
// boundary, asserted in debug builds).
#include "mobman/kinematics/forward_kinematics.hpp"
#include "mobman/model/mobile_manipulator.hpp"

namespace mobman {

// (3.132): the base frame B in the world for q_b = [x, y, beta].
Pose base_pose(double x, double y, double beta) noexcept;

// The arm's base frame A in the world: base_pose(q_b) * mount.
Pose arm_base_pose(const MobileManipulator& model, const VectorRef& q) noexcept;

// The end-effector pose in the world (3.133).
Pose whole_body_forward_kinematics(const MobileManipulator& model, const VectorRef& q) noexcept;

// The seed's task vector (3.131) of a world pose: [x_e, y_e, z_e] [m] and
// the Euler angles [roll, pitch, yaw] of R = Rz(yaw) Ry(pitch) Rx(roll) [rad]
// (the convention is the errata's: the seed names none). Singular at
// |pitch| = pi/2: controllers use the rotation-matrix error instead.
Vector6d task_vector(const Pose& end_effector) noexcept;

}  // namespace mobman
