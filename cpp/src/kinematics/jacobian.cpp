#include "mobman/kinematics/jacobian.hpp"

namespace mobman {

void jacobian_from_frames(int dof, const FrameArray& frames, Jacobian& J, JacobianFrame frame) noexcept {
  J.resize(6, dof);
  const Pose& tip = frames[static_cast<size_t>(dof)];
  for (int i = 0; i < dof; ++i) {
    const Pose& F = frames[static_cast<size_t>(i)];
    const Eigen::Vector3d z = F.R.col(2);
    J.col(i).head<3>() = z.cross(tip.p - F.p);
    J.col(i).tail<3>() = z;
  }
  if (frame == JacobianFrame::kTip) {
    const Eigen::Matrix3d Rt = tip.R.transpose();
    for (int i = 0; i < dof; ++i) {
      J.col(i).head<3>() = Rt * J.col(i).head<3>().eval();
      J.col(i).tail<3>() = Rt * J.col(i).tail<3>().eval();
    }
  }
}

void jacobian(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, Jacobian& J,
              JacobianFrame frame) noexcept {
  FrameArray frames;
  joint_frames(model, q, frames);
  jacobian_from_frames(model.dof(), frames, J, frame);
}

}  // namespace mobman
