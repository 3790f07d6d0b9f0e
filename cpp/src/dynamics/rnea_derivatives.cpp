#include "mobman/dynamics/rnea_derivatives.hpp"

#include <cassert>

#include "lanes.hpp"
#include "link_frames.hpp"

// The kernel is too large for GCC's inliner, which then calls small helpers
// out of line with their operands through memory: flattening it inlines them
// all (measured 1443 -> 1041 ns, interleaved, in the per-joint version).
// Not in the sanitized build: under ASan/UBSan's instrumentation the one
// flattened function took GCC over 23 min at -O1 (219 s without it, loaded),
// and that build checks correctness, not speed.
#if defined(__GNUC__) && !defined(MOBMAN_SANITIZE)
#define MOBMAN_FLATTEN __attribute__((flatten))
#else
#define MOBMAN_FLATTEN
#endif

namespace mobman {

namespace {

// Base-frame algorithm (Carpentier & Mansard, RSS 2018, section IV; the
// serial-chain form of Singh, Russell & Wensing, RA-L 2022), every spatial
// vector in the base frame in (linear, angular) layout. Per joint j: S_j its
// axis (p_j x z_j, z_j), psi_j = v_{j-1} x S_j (= dS_j/dt), phi_j = a_{j-1} x
// S_j + v_{j-1} x psi_j; per subchain j..n-1: the composite inertia Yc_j, the
// velocity-product matrix Bc_j and the force F_j. Moving joint j changes the
// velocity of each link k >= j by S_j x v_k + psi_j and its acceleration by
// S_j x a_k + phi_j + psi_j x v_k; the S_j x parts rotate the subchain
// rigidly. Hence for i >= j (row i a descendant)
//   dtau_i/dq_j  = (Yc_i S_i).phi_j + (Bc_i^T S_i).psi_j,
//   dtau_i/dqd_j = (Yc_i S_i).(2 psi_j) + (Bc_i^T S_i).S_j,
// and for i <= j (row i an ancestor, S_i fixed)
//   dtau_i/dq_j  = S_i.D_j,  D_j = Bc_j psi_j + Yc_j phi_j + S_j x* F_j,
//   dtau_i/dqd_j = S_i.E_j,  E_j = Bc_j S_j + Yc_j (2 psi_j),
//   M_ij = S_i.(Yc_j S_j).
// The velocity-product matrix of a body, B = v x* Y - Y v x + (Y v) x̄*
// (x̄*: the matrix of m -> m x* (Y v); 2 x IDSVA's B^C; Pinocchio's
// Inertia::variation + addForceCrossMatrix), is [[0, -[t]x], [[b]x, K]] with
// b = (m v + w x c) - (Y v)_lin = 0 identically (c = m com, the first
// moment). With h = Y v the momentum,
//   B = [[0, -2 [h_lin]x], [0, Ks - [h_ang]x]],
//   Ks = [w]x I - I [w]x - (c v^T + v c^T) + 2 (v.c) 1   (symmetric),
// so Bc is the summed momentum H and the summed Ks (12 numbers), and
//   B x = (2 x_w x H_lin, Ks x_w - H_ang x x_w),
//   B^T x = (0, 2 H_lin x x_v + Ks x_w + H_ang x x_w):
// B^T S has no linear part (Q below; its dot products are 3-vector ones).
// Layout: the recursions along the chain (frames, velocities,
// accelerations, subchain sums) run joint by joint; every per-joint term
// (inertias, momenta, forces, Ks, the subchain products) is computed for all
// joints at once, a component per array of lanes (lanes.hpp), so that it
// vectorises (measured 850 -> 761 ns, interleaved, against the same algebra
// in per-joint 6-vectors). Tried and not kept (no measurable gain): the lane
// terms as one loop body over the lanes in scalar form (vectorised by GCC
// across lanes, intermediates in registers); register running sums for the
// subchain sums; the pair products packed over the rows i (Eigen lanes or
// plain loops) or as packed 6-vector dot products on per-joint copies.
// Where the time goes (7 joints, ~750 ns, portable SSE2): ~680 lane
// operations per link (~4800 flops for 7 links: frames to base-frame
// inertias ~110 per link, momenta and forces ~120, Ks ~50, phi ~65, psi ~30,
// the four subchain products ~300), the pairs 18 multiply-adds per entry
// (~1700 flops for the three 7x7 matrices), the chain recursions and sines
// ~700: ~7000 flops against ~1900 for rnea.
template <class K>
MOBMAN_FLATTEN void derivatives_kernel(const ArmModel& model, const double* q, const VectorRef& qd,
                                       const VectorRef& qdd, MatrixJ& dtau_dq, MatrixJ& dtau_dqd, MatrixJ& M,
                                       const Environment& env) noexcept {
  constexpr int L = lanes::kLanes<chain::kCapacity<K::N>>;
  using A = lanes::Lanes<L>;
  using V = lanes::V3<L>;
  using Sym = lanes::Sym3<L>;
  const int n = chain::dof<K::N>(model);
  const chain::Trig<K::N> t(model, q);

  // Link frames (columns r0, r1, r2 of R, origin p) and the model's links.
  V r0, r1, r2, p, com;
  A m = A::Zero(), qdl = A::Zero(), qddl = A::Zero();
  Sym Icom;  // about the CoM, link axes
  chain::for_each_link_frame<K>(model, t, [&](int i, const Pose& F) {
    r0.set(i, F.R.col(0));
    r1.set(i, F.R.col(1));
    r2.set(i, F.R.col(2));
    p.set(i, F.p);
    const Inertial& in = model.joint(i).link;
    m(i) = in.mass;
    com.set(i, in.com);
    Icom.set(i, in.inertia);
    qdl(i) = qd(i);
    qddl(i) = qdd(i);
  });
  // Joint axes S = (sv, sw).
  const V& sw = r2;
  const V sv = cross(p, r2);
  // Velocities: of the parent (vpl, vpw) and of the link (vl, vw).
  V vpl, vpw, vl, vw;
  {
    Eigen::Vector3d cl = env.base.linear_velocity, cw = env.base.angular_velocity;
    for (int i = 0; i < n; ++i) {
      vpl.set(i, cl);
      vpw.set(i, cw);
      cl += sv.get(i) * qd(i);
      cw += sw.get(i) * qd(i);
      vl.set(i, cl);
      vw.set(i, cw);
    }
  }
  const V psl = cross(vpw, sv) + cross(vpl, sw), psw = cross(vpw, sw);  // psi
  // Accelerations (gravity as an upward acceleration of the base), of the
  // parent (apl, apw) and of the link (al, aw): a_i = a_{i-1} + S qdd + psi qd.
  V apl, apw, al, aw;
  {
    const V dl = sv * qddl + psl * qdl, dw = sw * qddl + psw * qdl;
    Eigen::Vector3d cl = env.base.linear_acceleration - env.gravity, cw = env.base.angular_acceleration;
    for (int i = 0; i < n; ++i) {
      apl.set(i, cl);
      apw.set(i, cw);
      cl += dl.get(i);
      cw += dw.get(i);
      al.set(i, cl);
      aw.set(i, cw);
    }
  }
  const V phl = cross(apw, sv) + cross(apl, sw) + cross(vpw, psl) + cross(vpl, psw);  // phi
  const V phw = cross(apw, sw) + cross(vpw, psw);

  // Each link's inertia in the base frame: first moment mc = m c with the CoM
  // c = p + R com, and I = R Icom R^T + m (|c|^2 1 - c c^T) (parallel axes at
  // the base origin), R Icom R^T = sum_b u_b r_b^T with u_b = R Icom e_b.
  const V c = p + r0 * com.x + r1 * com.y + r2 * com.z;
  V mc = c * m;
  Sym I;
  {
    const V u0 = r0 * Icom.xx + r1 * Icom.xy + r2 * Icom.xz;
    const V u1 = r0 * Icom.xy + r1 * Icom.yy + r2 * Icom.yz;
    const V u2 = r0 * Icom.xz + r1 * Icom.yz + r2 * Icom.zz;
    const A mc2 = dot(mc, c);
    I.xx = u0.x * r0.x + u1.x * r1.x + u2.x * r2.x - mc.x * c.x + mc2;
    I.yy = u0.y * r0.y + u1.y * r1.y + u2.y * r2.y - mc.y * c.y + mc2;
    I.zz = u0.z * r0.z + u1.z * r1.z + u2.z * r2.z - mc.z * c.z + mc2;
    I.xy = u0.x * r0.y + u1.x * r1.y + u2.x * r2.y - mc.x * c.y;
    I.xz = u0.x * r0.z + u1.x * r1.z + u2.x * r2.z - mc.x * c.z;
    I.yz = u0.y * r0.z + u1.y * r1.z + u2.y * r2.z - mc.y * c.z;
  }
  // Momentum h = Y v, force f = Y a + v x* h, and Ks.
  V hl = vl * m - cross(mc, vw), ha = cross(mc, vl) + I * vw;
  V fl = al * m - cross(mc, aw) + cross(vw, hl);
  V fa = cross(mc, al) + I * aw + cross(vw, ha) + cross(vl, hl);
  Sym Ks;
  {
    const A px = mc.x * vl.x, py = mc.y * vl.y, pz = mc.z * vl.z;
    Ks.xx = 2.0 * (vw.y * I.xz - vw.z * I.xy + py + pz);
    Ks.yy = 2.0 * (vw.z * I.xy - vw.x * I.yz + px + pz);
    Ks.zz = 2.0 * (vw.x * I.yz - vw.y * I.xz + px + py);
    Ks.xy = vw.z * (I.xx - I.yy) + vw.y * I.yz - vw.x * I.xz - mc.x * vl.y - vl.x * mc.y;
    Ks.xz = vw.y * (I.zz - I.xx) + vw.x * I.xy - vw.z * I.yz - mc.x * vl.z - vl.x * mc.z;
    Ks.yz = vw.x * (I.yy - I.zz) + vw.z * I.xz - vw.y * I.xy - mc.y * vl.z - vl.y * mc.z;
  }
  // Sums over the subchains: Yc = (m, mc, I), Bc = (H, Ks), F.
  lanes::suffix_sum(m, n);
  lanes::suffix_sum(mc, n);
  lanes::suffix_sum(I, n);
  lanes::suffix_sum(hl, n);
  lanes::suffix_sum(ha, n);
  lanes::suffix_sum(Ks, n);
  lanes::suffix_sum(fl, n);
  lanes::suffix_sum(fa, n);
  // Products with the subchain quantities. Y x = (m x_v - mc x x_w, mc x x_v + I x_w).
  const auto inertia_times = [&](const V& xv, const V& xw, V& ol, V& oa) {
    ol = xv * m - cross(mc, xw);
    oa = cross(mc, xv) + I * xw;
  };
  V Pl, Pa;  // Yc S
  inertia_times(sv, sw, Pl, Pa);
  const V ksw = Ks * sw, hsw = cross(ha, sw);
  const V Q = 2.0 * cross(hl, sv) + ksw + hsw;  // angular part of Bc^T S
  V El, Ea;                                      // Bc S + 2 Yc psi
  inertia_times(psl, psw, El, Ea);
  El = 2.0 * El + 2.0 * cross(sw, hl);
  Ea = 2.0 * Ea + ksw - hsw;
  V Dl, Da;  // Bc psi + Yc phi + S x* F
  inertia_times(phl, phw, Dl, Da);
  Dl = Dl + 2.0 * cross(psw, hl) + cross(sw, fl);
  Da = Da + Ks * psw - cross(ha, psw) + cross(sw, fa) + cross(sv, fl);

  dtau_dq.resize(n, n);
  dtau_dqd.resize(n, n);
  M.resize(n, n);
  double* const Mp = M.data();
  double* const Dq = dtau_dq.data();
  double* const Dv = dtau_dqd.data();
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i <= j; ++i) {
      Mp[j * n + i] = sv.dot(i, Pl, j) + sw.dot(i, Pa, j);
      Dq[j * n + i] = sv.dot(i, Dl, j) + sw.dot(i, Da, j);
      Dv[j * n + i] = sv.dot(i, El, j) + sw.dot(i, Ea, j);
    }
    for (int i = j + 1; i < n; ++i) {
      Dq[j * n + i] = Pl.dot(i, phl, j) + Pa.dot(i, phw, j) + Q.dot(i, psw, j);
      Dv[j * n + i] = 2.0 * (Pl.dot(i, psl, j) + Pa.dot(i, psw, j)) + Q.dot(i, sw, j);
    }
  }
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i) Mp[j * n + i] = Mp[i * n + j];
}

}  // namespace

void rnea_derivatives(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& qdd,
                      MatrixJ& dtau_dq, MatrixJ& dtau_dqd, MatrixJ& M, const Environment& env) noexcept {
  assert(q.size() == model.dof() && qd.size() == model.dof() && qdd.size() == model.dof());
  chain::dispatch(model, [&](auto K) { derivatives_kernel<decltype(K)>(model, q.data(), qd, qdd, dtau_dq, dtau_dqd, M, env); });
}

}  // namespace mobman
