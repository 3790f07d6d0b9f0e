#include "mobman/dynamics/gravity.hpp"

#include <array>
#include <cassert>

#include "../kinematics/chain.hpp"

namespace mobman {

namespace {

// For the kernel K (chain.hpp): frames as 4-vectors, all sines and cosines
// first, unrolled for a known joint count.
template <class K>
void gravity_kernel(const ArmModel& model, const double* q, VectorJ& g, const Eigen::Vector3d& gvec) noexcept {
  constexpr int kCap = chain::kCapacity<K::N>;
  const int n = chain::dof<K::N>(model);
  const chain::Trig<K::N> t(model, q);
  // Link i's frame is F_{i-1} Rz(q_i): joint i's origin and axis are those of
  // F_{i-1}, the link's centre of mass is F_{i-1} (Rz(q_i) c_i).
  std::array<Eigen::Vector4d, kCap> origin, axis, moment;  // base frame; moment = m_i c_i
  chain::Frame4 F = chain::Frame4::from(model.joint(0).placement);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    const Inertial& link = model.joint(i).link;
    const double c = t.c[i], s = t.s[i];
    origin[k] = F.c[3];
    axis[k] = F.c[2];
    const Eigen::Vector3d rc(c * link.com(0) - s * link.com(1), s * link.com(0) + c * link.com(1), link.com(2));
    moment[k] = link.mass * chain::times(F, rc);
    if (i + 1 < n) F = chain::step<K>(F, c, s, model.joint(i + 1).placement);
  }
  g.resize(n);
  double m_sub = 0.0;
  Eigen::Vector3d h_sub = Eigen::Vector3d::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<size_t>(i);
    m_sub += model.joint(i).link.mass;
    h_sub += moment[k].template head<3>();
    // (3.49): torque balancing the weight m_sub g acting at the subchain's CoM.
    g(i) = -axis[k].template head<3>().dot((h_sub - m_sub * origin[k].template head<3>()).cross(gvec));
  }
}

}  // namespace

void gravity(const ArmModel& model, const VectorRef& q, VectorJ& g, const Eigen::Vector3d& gvec) noexcept {
  assert(q.size() == model.dof());
  chain::dispatch(model, [&](auto K) { gravity_kernel<decltype(K)>(model, q.data(), g, gvec); });
}

Eigen::Vector3d root_gravity(const ArmModel& model) {
  return model.extraction().base_in_root.R.transpose() * kStandardGravity;
}

}  // namespace mobman
