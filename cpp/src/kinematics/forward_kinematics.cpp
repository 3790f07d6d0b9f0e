#include "mobman/kinematics/forward_kinematics.hpp"

#include <cassert>
#include <cmath>

namespace mobman {

Pose forward_kinematics(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) noexcept {
  assert(q.size() == model.dof());
  const int n = model.dof();
  Pose T = model.joint(0).placement;
  for (int i = 0; i < n; ++i) {
    if (i > 0) T = T * model.joint(i).placement;
    T = rotate_z(T, std::cos(q(i)), std::sin(q(i)));
  }
  return T * model.tip_placement();
}

void joint_frames(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, FrameArray& frames) noexcept {
  assert(q.size() == model.dof());
  const int n = model.dof();
  frames[0] = model.joint(0).placement;
  for (int i = 0; i < n; ++i) {
    const Pose link = rotate_z(frames[static_cast<size_t>(i)], std::cos(q(i)), std::sin(q(i)));
    const Pose& next = (i + 1 < n) ? model.joint(i + 1).placement : model.tip_placement();
    frames[static_cast<size_t>(i + 1)] = link * next;
  }
}

}  // namespace mobman
