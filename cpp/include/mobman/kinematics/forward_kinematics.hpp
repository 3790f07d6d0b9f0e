#pragma once
// Forward kinematics of an ArmModel (seed 3.1-3.2). Hot path: no allocation,
// noexcept; q must have model.dof() entries (checked at the Python boundary,
// asserted in debug builds).
#include <array>

#include "mobman/model/arm_model.hpp"

namespace mobman {

// Frames of a chain: frames[i] for i < dof is joint i+1's frame (its z axis is
// that joint's axis; it moves with link i, link 0 being the base); for a DH
// model it is DH frame i. frames[dof] is the tip (flange). All in the base frame.
using FrameArray = std::array<Pose, kMaxDof + 1>;

// Tip (flange) pose in the base frame.
Pose forward_kinematics(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) noexcept;

// Every joint frame and the tip, in the base frame (seed 3.2, partial products).
void joint_frames(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, FrameArray& frames) noexcept;

}  // namespace mobman
