#include "mobman/kinematics/center_of_mass.hpp"

#include <cmath>

namespace mobman {

Eigen::Vector3d center_of_mass(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) noexcept {
  // (3.15)/(3.22): sum of m_i * (link frame_i * c_i) over the total mass; a
  // link's frame is its joint frame rotated by q_i.
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  Pose F = model.joint(0).placement;
  for (int i = 0; i < model.dof(); ++i) {
    if (i > 0) F = F * model.joint(i).placement;
    F = rotate_z(F, std::cos(q(i)), std::sin(q(i)));
    const Inertial& link = model.joint(i).link;
    weighted += link.mass * (F * link.com);
  }
  return weighted / model.total_mass();
}

}  // namespace mobman
