#include "mobman/dynamics/rnea_derivatives.hpp"

#include <array>
#include <cassert>

#include "link_frames.hpp"
#include "mobman/dynamics/spatial.hpp"

namespace mobman {

using namespace spatial;

namespace {

template <class K>
void derivatives_kernel(const ArmModel& model, const double* q, const VectorRef& qd, const VectorRef& qdd,
                        MatrixJ& dtau_dq, MatrixJ& dtau_dqd, MatrixJ& M, const Environment& env) noexcept {
  constexpr int kCap = chain::kCapacity<K::N>;
  const int n = chain::dof<K::N>(model);
  const chain::Trig<K::N> t(model, q);
  // Every quantity in the base frame. Per joint i: S (joint motion), dS =
  // v_i x S, dV/dq_i, dA/dq_i, dA/dqd_i (the effect of joint i on the
  // velocity and acceleration of the links after it), and per subchain the
  // composite inertia Y, its variation dY and the transmitted force f (Y, dY
  // in their structured forms, spatial.hpp).
  std::array<BodyInertia, kCap> Y;
  std::array<InertiaVariation, kCap> dY;
  std::array<Vector6d, kCap> S, dVdq, dAdq, dAdv, f, dFda, dFdq, dFdv, dYtS;
  Vector6d v, a;  // of the parent; a includes gravity as an upward base acceleration
  v << env.base.linear_velocity, env.base.angular_velocity;
  a << env.base.linear_acceleration - env.gravity, env.base.angular_acceleration;
  chain::for_each_link_frame<K>(model, t, [&](int i, const Pose& F) {
    const auto k = static_cast<size_t>(i);
    S[k] = joint_motion(F);
    const Vector6d vi = v + S[k] * qd(i);
    const Vector6d dS = motion_cross(vi, S[k]);
    const Vector6d ai = a + S[k] * qdd(i) + dS * qd(i);
    Y[k] = to_parent(F, body_inertia(model.joint(i).link));
    const Vector6d h = Y[k] * vi;
    f[k] = Y[k] * ai + force_cross(vi, h);
    dVdq[k] = motion_cross(v, S[k]);
    dAdq[k] = motion_cross(a, S[k]) + motion_cross(v, dVdq[k]);
    dAdv[k] = dS + dVdq[k];
    dY[k] = InertiaVariation(Y[k], vi, h);
    v = vi;
    a = ai;
  });
  dtau_dq.resize(n, n);
  dtau_dqd.resize(n, n);
  M.resize(n, n);
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<size_t>(i);
    dFda[k] = Y[k] * S[k];
    for (int j = i; j < n; ++j) M(i, j) = M(j, i) = S[k].dot(dFda[static_cast<size_t>(j)]);
    dFdq[k] = dY[k] * dVdq[k] + Y[k] * dAdq[k];
    dYtS[k] = dY[k].transpose_times(S[k]);
    for (int j = i + 1; j < n; ++j) {
      const auto l = static_cast<size_t>(j);
      dtau_dq(j, i) = dFda[l].dot(dAdq[k]) + dYtS[l].dot(dVdq[k]);
      dtau_dqd(j, i) = dFda[l].dot(dAdv[k]) + dYtS[l].dot(S[k]);
    }
    for (int j = i; j < n; ++j) dtau_dq(i, j) = S[k].dot(dFdq[static_cast<size_t>(j)]);
    dFdq[k] += force_cross(S[k], f[k]);
    dFdv[k] = dY[k] * S[k] + Y[k] * dAdv[k];
    for (int j = i; j < n; ++j) dtau_dqd(i, j) = S[k].dot(dFdv[static_cast<size_t>(j)]);
    if (i > 0) {
      Y[k - 1] += Y[k];
      dY[k - 1] += dY[k];
      f[k - 1] += f[k];
    }
  }
}

}  // namespace

void rnea_derivatives(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& qdd,
                      MatrixJ& dtau_dq, MatrixJ& dtau_dqd, MatrixJ& M, const Environment& env) noexcept {
  assert(q.size() == model.dof() && qd.size() == model.dof() && qdd.size() == model.dof());
  chain::dispatch(model, [&](auto K) { derivatives_kernel<decltype(K)>(model, q.data(), qd, qdd, dtau_dq, dtau_dqd, M, env); });
}

}  // namespace mobman
