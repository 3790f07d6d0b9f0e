#include "mobman/dynamics/energy.hpp"

#include <array>
#include <cassert>

#include "link_frames.hpp"
#include "mobman/spatial/inertia.hpp"
#include "mobman/kinematics/center_of_mass.hpp"

namespace mobman {

using namespace spatial;

namespace {

template <class K>
double kinetic_energy_kernel(const ArmModel& model, const double* q, const VectorRef& qd,
                             const BaseMotion& base) noexcept {
  // (3.23) per link: 1/2 v^T I v with the link's spatial velocity and inertia.
  const int n = chain::dof<K::N>(model);
  const chain::Trig<K::N> t(model, q);
  Motion v{base.linear_velocity, base.angular_velocity};
  double T = 0.0;
  for (int i = 0; i < n; ++i) {
    v = to_child(rotate_z(model.joint(i).placement, t.c[i], t.s[i]), v);
    v.w.z() += qd(i);
    const Force p = model.link_inertia(i) * v;
    T += 0.5 * (v.w.dot(p.n) + v.v.dot(p.f));
  }
  return T;
}

}  // namespace

double kinetic_energy(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const BaseMotion& base) noexcept {
  assert(q.size() == model.dof() && qd.size() == model.dof());
  return chain::dispatch_dof(model, [&](auto K) { return kinetic_energy_kernel<decltype(K)>(model, q.data(), qd, base); });
}

double potential_energy(const ArmModel& model, const VectorRef& q, const Eigen::Vector3d& gravity) noexcept {
  assert(q.size() == model.dof());
  // (3.38) with the sign that makes P grow with height: P = -sum m_i g^T c_i
  // = -m g^T c with the arm's centre of mass c (kinematics/center_of_mass).
  return -model.total_mass() * gravity.dot(center_of_mass(model, q));
}

}  // namespace mobman
