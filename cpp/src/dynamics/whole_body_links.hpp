#pragma once
// Internal: the arm's links in the base frame B (through the mount), for the
// effective base parameters (their yaw inertia's rate needs each link's
// velocity): each link's inertia about B's origin and its joint's axis as a
// motion in B. (The mass matrix carries the CRBA's own sweep on into B
// instead: dynamics/mass_matrix.hpp.)
#include <array>

#include "mobman/kinematics/forward_kinematics.hpp"
#include "mobman/model/mobile_manipulator.hpp"
#include "mobman/spatial/inertia.hpp"

namespace mobman::whole_body {

struct LinksInBase {
  std::array<BodyInertia, kMaxDof> inertia;  // link i about B's origin, B's axes
  std::array<Vector6d, kMaxDof> axis;        // joint i's unit motion (p x z, z) in B

  LinksInBase(const MobileManipulator& model, const VectorRef& q_a) noexcept {
    FrameArray frames;  // joint frames in A
    joint_frames(model.arm(), q_a, frames);
    for (int i = 0; i < model.arm_dof(); ++i) {
      const auto k = static_cast<size_t>(i);
      const Pose link = model.mount() * rotate_z(frames[k], std::cos(q_a(i)), std::sin(q_a(i)));
      inertia[k] = spatial::to_parent(link, model.arm().link_inertia(i));
      axis[k] = spatial::joint_motion(link);
    }
  }
};

}  // namespace mobman::whole_body
