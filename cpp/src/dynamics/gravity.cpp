#include "mobman/dynamics/gravity.hpp"

#include <array>
#include <cassert>
#include <cmath>

namespace mobman {

void gravity(const ArmModel& model, const VectorRef& q, VectorJ& g, const Eigen::Vector3d& gvec) noexcept {
  assert(q.size() == model.dof());
  const int n = model.dof();
  std::array<Eigen::Vector3d, kMaxDof> origin, axis;  // joint i in the base frame
  std::array<double, kMaxDof> mass;
  std::array<Eigen::Vector3d, kMaxDof> moment;  // m_i c_i, base frame
  Pose F = model.joint(0).placement;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    if (i > 0) F = F * model.joint(i).placement;
    F = rotate_z(F, std::cos(q(i)), std::sin(q(i)));
    origin[k] = F.p;
    axis[k] = F.R.col(2);
    const Inertial& link = model.joint(i).link;
    mass[k] = link.mass;
    moment[k] = link.mass * (F * link.com);
  }
  g.resize(n);
  double m_sub = 0.0;
  Eigen::Vector3d h_sub = Eigen::Vector3d::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<size_t>(i);
    m_sub += mass[k];
    h_sub += moment[k];
    // (3.49): torque balancing the weight m_sub g acting at the subchain's CoM.
    g(i) = -axis[k].dot((h_sub - m_sub * origin[k]).cross(gvec));
  }
}

}  // namespace mobman
