#include "mobman/kinematics/jacobian_derivative.hpp"

#include <cassert>

namespace mobman {

Eigen::Matrix<double, 6, 1> jacobian_derivative_times_velocity(const ArmModel& model,
                                                               const Eigen::Ref<const Eigen::VectorXd>& q,
                                                               const Eigen::Ref<const Eigen::VectorXd>& qd) noexcept {
  assert(q.size() == model.dof() && qd.size() == model.dof());
  const int n = model.dof();
  FrameArray F;
  joint_frames(model, q, F);
  const Eigen::Vector3d p = F[static_cast<size_t>(n)].p;
  // Tip velocity and, per axis, its rate of change, accumulated base to tip.
  Eigen::Vector3d v_tip = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) v_tip += qd(i) * F[static_cast<size_t>(i)].R.col(2).cross(p - F[static_cast<size_t>(i)].p);
  Eigen::Vector3d w = Eigen::Vector3d::Zero();      // angular velocity of the link carrying axis i
  Eigen::Vector3d v_o = Eigen::Vector3d::Zero();    // velocity of origin o_i
  Eigen::Matrix<double, 6, 1> out = Eigen::Matrix<double, 6, 1>::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& z = F[static_cast<size_t>(i)].R.col(2);
    const Eigen::Vector3d& o = F[static_cast<size_t>(i)].p;
    if (i > 0) {  // o_i moves with link i-1: v_o(i) = v_o(i-1) + w(i-1 link) x (o_i - o_{i-1})
      const Eigen::Vector3d& o_prev = F[static_cast<size_t>(i - 1)].p;
      v_o += w.cross(o - o_prev);
    }
    const Eigen::Vector3d zdot = w.cross(z);
    out.head<3>() += qd(i) * (zdot.cross(p - o) + z.cross(v_tip - v_o));
    out.tail<3>() += qd(i) * zdot;
    w += qd(i) * z;
  }
  return out;
}

}  // namespace mobman
