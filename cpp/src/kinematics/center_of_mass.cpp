#include "mobman/kinematics/center_of_mass.hpp"

#include <cassert>

#include "chain.hpp"

namespace mobman {
namespace {

template <class K>
Eigen::Vector3d center_of_mass_n(const ArmModel& model, const double* q) noexcept {
  // (3.15)/(3.22): sum of m_i * (link frame_i * c_i) over the total mass. Link
  // i's frame is F_{i-1} Rz(q_i), so its centre of mass is F_{i-1} (Rz(q_i) c_i).
  const int n = chain::dof<K::N>(model);
  const chain::Trig<K::N> t(model, q);
  Eigen::Vector4d weighted = Eigen::Vector4d::Zero();
  chain::Frame4 F = chain::Frame4::from(model.joint(0).placement);
  for (int i = 0; i < n; ++i) {
    const Inertial& link = model.joint(i).link;
    const double c = t.c[i], s = t.s[i];
    const Eigen::Vector3d rc(c * link.com(0) - s * link.com(1), s * link.com(0) + c * link.com(1), link.com(2));
    weighted += link.mass * chain::times(F, rc);
    if (i + 1 < n) F = chain::step<K>(F, c, s, model.joint(i + 1).placement);
  }
  return weighted.head<3>() / model.total_mass();
}

}  // namespace

Eigen::Vector3d center_of_mass(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) noexcept {
  assert(q.size() == model.dof());
  return chain::dispatch(model, [&](auto K) { return center_of_mass_n<decltype(K)>(model, q.data()); });
}

}  // namespace mobman
