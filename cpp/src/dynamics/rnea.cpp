#include "mobman/dynamics/rnea.hpp"

#include <array>
#include <cassert>

#include "link_frames.hpp"
#include "mobman/spatial/inertia.hpp"

namespace mobman {

using namespace spatial;

namespace {

// The RNEA for the kernel K (link_frames.hpp: unrolled for a known joint
// count), all sines and cosines first.
template <class K>
void rnea_kernel(const ArmModel& model, const double* q, const VectorRef& qd, const VectorRef& qdd, VectorJ& tau,
                 const Environment& env, Force* base_wrench) noexcept {
  constexpr int kCap = chain::kCapacity<K::N>;
  const int n = chain::dof<K::N>(model);
  const chain::Trig<K::N> t(model, q);
  std::array<Pose, kCap> X;  // link i in link i-1 (link -1: the base)
  std::array<Force, kCap> f;                      // force transmitted by joint i, link-i frame
  // Gravity enters as an upward acceleration of the base (Featherstone 5.3).
  Motion v{env.base.linear_velocity, env.base.angular_velocity};
  Motion a{env.base.linear_acceleration - env.gravity, env.base.angular_acceleration};
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    X[k] = rotate_z(model.joint(i).placement, t.c[i], t.s[i]);
    Motion vi = to_child(X[k], v);
    Motion ai = to_child(X[k], a);
    vi.w.z() += qd(i);
    // a_i = X a_{i-1} + S qdd_i + v_i x S qd_i, S = (e_z, 0).
    ai.w += cross_z(vi.w) * qd(i);
    ai.w.z() += qdd(i);
    ai.v += cross_z(vi.v) * qd(i);
    // f = I a + v x* I v, written with the classical acceleration of the
    // frame origin a' = a_v + w x v (the Newton-Euler equations about the
    // origin): 57 multiplications instead of 66.
    const BodyInertia& I = model.link_inertia(i);
    const Vector3d ac = ai.v + vi.w.cross(vi.v);
    const Vector3d wh = vi.w.cross(I.h);
    f[k].n = I.I * ai.w + vi.w.cross(I.I * vi.w) + I.h.cross(ac);
    f[k].f = I.m * ac + ai.w.cross(I.h) + vi.w.cross(wh);
    v = vi;
    a = ai;
  }
  tau.resize(n);
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<size_t>(i);
    tau(i) = f[k].n.z();
    if (i > 0) f[k - 1] += to_parent(X[k], f[k]);
  }
  if (base_wrench) *base_wrench = to_parent(X[0], f[0]);
}

}  // namespace

void rnea(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& qdd, VectorJ& tau,
          const Environment& env) noexcept {
  assert(q.size() == model.dof() && qd.size() == model.dof() && qdd.size() == model.dof());
  chain::dispatch_dof(model, [&](auto K) { rnea_kernel<decltype(K)>(model, q.data(), qd, qdd, tau, env, nullptr); });
}

void rnea(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& qdd, VectorJ& tau,
          const Environment& env, Force& base_wrench) noexcept {
  assert(q.size() == model.dof() && qd.size() == model.dof() && qdd.size() == model.dof());
  chain::dispatch_dof(model,
                      [&](auto K) { rnea_kernel<decltype(K)>(model, q.data(), qd, qdd, tau, env, &base_wrench); });
}

}  // namespace mobman
