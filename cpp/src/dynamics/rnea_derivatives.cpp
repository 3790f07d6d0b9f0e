#include "mobman/dynamics/rnea_derivatives.hpp"

#include <array>
#include <cassert>

#include "link_frames.hpp"
#include "mobman/dynamics/spatial.hpp"

// The kernel is too large for GCC's inliner, which then calls the spatial
// helpers (motion_cross, to_parent, BodyInertia * x, ...) out of line with
// their 6-vectors through memory: flattening it inlines them all (measured
// 1443 -> 1041 ns, interleaved).
#if defined(__GNUC__)
#define MOBMAN_FLATTEN __attribute__((flatten))
#else
#define MOBMAN_FLATTEN
#endif

namespace mobman {

using namespace spatial;

namespace {

// The velocity-product matrix of a body (or a sum of bodies) in the base
// frame: B = v x* Y - Y v x + (Y v) x̄*, with x̄* the matrix of m -> m x* (Y v)
// (2 x IDSVA's B^C, Singh, Russell & Wensing, RA-L 2022; Pinocchio's
// Inertia::variation + addForceCrossMatrix). In the (linear, angular) layout
// it is [[0, -[t]x], [[b]x, K]] with b = a - (Y v)_lin, a = m v + w x c
// (spatial.hpp's InertiaVariation, c = Y.h the first moment), and (Y v)_lin =
// m v - c x w = a: b is identically zero. With h = Y v the momentum,
//   B = [[0, -2 [h_lin]x], [0, Ks - [h_ang]x]],
//   Ks = [w]x I - I [w]x - (c v^T + v c^T) + 2 (v.c) 1   (symmetric),
// so a sum over bodies is the summed momentum and the summed Ks (12 numbers),
//   B x = (2 x_w x h_lin, Ks x_w - h_ang x x_w),
//   B^T x = (0, 2 h_lin x x_v + Ks x_w + h_ang x x_w),
// and B^T S has no linear part (its dot products are 3-vector ones).
struct VelocityProduct {
  Vector6d h = Vector6d::Zero();  // momentum (linear, angular)
  double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;  // Ks

  VelocityProduct() noexcept = default;
  // Y: the body's inertia, vel = (v, w) its velocity, mom = Y vel. Ks
  // entry by entry ([w]x I + ([w]x I)^T for the symmetric I): 30
  // multiplications instead of 45 for the dense products.
  VelocityProduct(const BodyInertia& Y, const Vector6d& vel, const Vector6d& mom) noexcept : h(mom) {
    const double vx = vel(0), vy = vel(1), vz = vel(2), wx = vel(3), wy = vel(4), wz = vel(5);
    const double cx = Y.h.x(), cy = Y.h.y(), cz = Y.h.z();
    const Matrix3d& I = Y.I;
    const double px = cx * vx, py = cy * vy, pz = cz * vz;
    xx = 2.0 * (wy * I(2, 0) - wz * I(1, 0) + py + pz);
    yy = 2.0 * (wz * I(0, 1) - wx * I(2, 1) + px + pz);
    zz = 2.0 * (wx * I(1, 2) - wy * I(0, 2) + px + py);
    xy = wz * (I(0, 0) - I(1, 1)) + wy * I(2, 1) - wx * I(2, 0) - cx * vy - vx * cy;
    xz = wy * (I(2, 2) - I(0, 0)) + wx * I(1, 0) - wz * I(1, 2) - cx * vz - vx * cz;
    yz = wx * (I(1, 1) - I(2, 2)) + wz * I(0, 2) - wy * I(0, 1) - cy * vz - vy * cz;
  }
  VelocityProduct& operator+=(const VelocityProduct& o) noexcept {
    h += o.h;
    xx += o.xx, yy += o.yy, zz += o.zz, xy += o.xy, xz += o.xz, yz += o.yz;
    return *this;
  }
  Vector3d ks_times(const Vector3d& x) const noexcept {
    return Vector3d(xx * x.x() + xy * x.y() + xz * x.z(), xy * x.x() + yy * x.y() + yz * x.z(),
                    xz * x.x() + yz * x.y() + zz * x.z());
  }
  Vector6d operator*(const Vector6d& x) const noexcept {
    const Vector3d xw = x.tail<3>();
    Vector6d out;
    out.head<3>() = 2.0 * xw.cross(h.head<3>());
    out.tail<3>() = ks_times(xw) - h.tail<3>().cross(xw);
    return out;
  }
  // The angular part of B^T x (the linear part is zero).
  Vector3d transpose_times(const Vector6d& x) const noexcept {
    const Vector3d xw = x.tail<3>();
    return 2.0 * h.head<3>().cross(x.head<3>()) + ks_times(xw) + h.tail<3>().cross(xw);
  }
};

// Base-frame algorithm (Carpentier & Mansard 2018, section IV; the serial-chain
// form of Singh, Russell & Wensing 2022). Per joint j: S_j its axis, psi_j =
// v_{j-1} x S_j (= dS_j/dt), phi_j = a_{j-1} x S_j + v_{j-1} x psi_j; per
// subchain j..n-1: composite inertia Yc_j, velocity product Bc_j, force F_j.
// Moving joint j changes the velocity of each link k >= j by S_j x v_k +
// psi_j and its acceleration by S_j x a_k + phi_j + psi_j x v_k; the S_j x
// parts rotate the subchain rigidly. Hence, for i >= j (row i a descendant):
//   dtau_i/dq_j  = (Yc_i S_i).phi_j + (Bc_i^T S_i).psi_j,
//   dtau_i/dqd_j = (Yc_i S_i).(2 psi_j) + (Bc_i^T S_i).S_j,
// and for i <= j (row i an ancestor, S_i fixed):
//   dtau_i/dq_j  = S_i.D_j, D_j = Bc_j psi_j + Yc_j phi_j + S_j x* F_j,
//   dtau_i/dqd_j = S_i.E_j, E_j = Bc_j S_j + Yc_j (2 psi_j),
//   M_ij = S_i.(Yc_j S_j).
template <class K>
MOBMAN_FLATTEN void derivatives_kernel(const ArmModel& model, const double* q, const VectorRef& qd, const VectorRef& qdd,
                        MatrixJ& dtau_dq, MatrixJ& dtau_dqd, MatrixJ& M, const Environment& env) noexcept {
  constexpr int kCap = chain::kCapacity<K::N>;
  const int n = chain::dof<K::N>(model);
  const chain::Trig<K::N> t(model, q);
  std::array<BodyInertia, kCap> Y;  // link i's inertia, then the composite of links i..n-1
  std::array<VelocityProduct, kCap> B;
  std::array<Vector6d, kCap> S, psi, phi, F, P, D, E;
  std::array<Vector3d, kCap> Q;  // angular part of Bc_i^T S_i
  Vector6d v, a;  // of the parent; a includes gravity as an upward base acceleration
  v << env.base.linear_velocity, env.base.angular_velocity;
  a << env.base.linear_acceleration - env.gravity, env.base.angular_acceleration;
  chain::for_each_link_frame<K>(model, t, [&](int i, const Pose& L) {
    const auto k = static_cast<size_t>(i);
    S[k] = joint_motion(L);
    psi[k] = motion_cross(v, S[k]);
    phi[k] = motion_cross(a, S[k]) + motion_cross(v, psi[k]);
    v += S[k] * qd(i);
    a += S[k] * qdd(i) + psi[k] * qd(i);
    Y[k] = to_parent(L, body_inertia(model.joint(i).link));
    const Vector6d h = Y[k] * v;
    F[k] = Y[k] * a + force_cross(v, h);
    B[k] = VelocityProduct(Y[k], v, h);
  });
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<size_t>(i);
    P[k] = Y[k] * S[k];
    Q[k] = B[k].transpose_times(S[k]);
    E[k] = B[k] * S[k] + 2.0 * (Y[k] * psi[k]);
    D[k] = B[k] * psi[k] + Y[k] * phi[k] + force_cross(S[k], F[k]);
    if (i > 0) {
      Y[k - 1] += Y[k];
      B[k - 1] += B[k];
      F[k - 1] += F[k];
    }
  }
  dtau_dq.resize(n, n);
  dtau_dqd.resize(n, n);
  M.resize(n, n);
  for (int j = 0; j < n; ++j) {
    const auto l = static_cast<size_t>(j);
    for (int i = 0; i <= j; ++i) {
      const Vector6d& Si = S[static_cast<size_t>(i)];
      M(i, j) = M(j, i) = Si.dot(P[l]);
      dtau_dq(i, j) = Si.dot(D[l]);
      dtau_dqd(i, j) = Si.dot(E[l]);
    }
    for (int i = j + 1; i < n; ++i) {
      const auto k = static_cast<size_t>(i);
      dtau_dq(i, j) = P[k].dot(phi[l]) + Q[k].dot(psi[l].template tail<3>());
      dtau_dqd(i, j) = 2.0 * P[k].dot(psi[l]) + Q[k].dot(S[l].template tail<3>());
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
