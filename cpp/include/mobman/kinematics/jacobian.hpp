#pragma once
// Geometric Jacobian of the tip: rows (v_x, v_y, v_z, w_x, w_y, w_z) with v the
// velocity of the tip origin. Hot path: no allocation, noexcept.
#include "mobman/kinematics/forward_kinematics.hpp"

namespace mobman {

enum class JacobianFrame {
  kBase,  // v and w in base-frame coordinates (KDL's ChainJntToJacSolver; Pinocchio LOCAL_WORLD_ALIGNED)
  kTip,   // v and w in tip-frame coordinates (Pinocchio LOCAL)
};

void jacobian(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, Jacobian& J,
              JacobianFrame frame = JacobianFrame::kBase) noexcept;

// The same from frames already computed by joint_frames (saves the FK pass).
void jacobian_from_frames(int dof, const FrameArray& frames, Jacobian& J,
                          JacobianFrame frame = JacobianFrame::kBase) noexcept;

}  // namespace mobman
