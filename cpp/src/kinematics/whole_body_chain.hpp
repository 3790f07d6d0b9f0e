#pragma once
// Internal: the arm's chain product (chain.hpp) started at its base frame in
// the world, A = B(q_b) mount (3.132), shared by the whole-body forward
// kinematics and Jacobians. Why (bench/bench_whole_body.cpp, bench/RESULTS.md):
// the arm-then-world form (forward kinematics in A, then A * T, and for the
// Jacobian every column rotated by R_A) cost two pose products and 14
// 3-vector rotations more, and a libm sine and cosine of beta per call on
// top of the arm's. Here beta's sine and cosine come with the arm's from one
// vectorised sincos_all (q = [x, y, beta, q_a]: beta and q_a are contiguous),
// and A P_0 = Rz(beta) (mount P_0) + (x, y, 0) is a step of the same shape as
// the joints'. Results differ from the arm-then-world form only by rounding.
#include "chain.hpp"
#include "mobman/model/mobile_manipulator.hpp"

namespace mobman::chain {

// The base's heading: cos and sin of beta, and the base frame's origin (x, y, 0).
struct BaseHeading {
  double c, s, x, y;
};

// Runs the arm's chain in world coordinates and calls on_frame(i, F_i) for
// i = 0..n, F_i = A P_0 Rz(q_1) ... Rz(q_i) P_i (F_n the end-effector);
// returns F_n, and the heading in `base`.
template <class K, class OnFrame>
MOBMAN_CHAIN_INLINE Frame4 run_in_world(const MobileManipulator& model, const double* q, BaseHeading& base,
                                        OnFrame&& on_frame) noexcept {
  const ArmModel& arm = model.arm();
  const int n = dof<K::N>(arm);
  double s[kCapacity<K::N> + 1], c[kCapacity<K::N> + 1];  // [beta, q_1 .. q_n]
  sincos_all(q + 2, n + 1, s, c);
  base = {c[0], s[0], q[0], q[1]};
  const Step A0 = rz_times(c[0], s[0], model.mount() * arm.joint(0).placement);
  Frame4 F;
  for (int j = 0; j < 4; ++j) F.c[j] << A0.a[j][0], A0.a[j][1], A0.a[j][2], j < 3 ? 0.0 : 1.0;
  F.c[3](0) += q[0];
  F.c[3](1) += q[1];
  on_frame(0, F);
  for (int i = 0; i < n; ++i) {
    F = step<K>(F, c[i + 1], s[i + 1], placement(arm, i + 1));
    on_frame(i + 1, F);
  }
  return F;
}

// The arm's Jacobian columns in the world, written into columns first ..
// first + n - 1 of J (6 rows: linear, angular): joint i's axis z_i and
// v_i = z_i x (p_E - o_i). Returns the end-effector's frame in the world,
// and the heading in `base`.
template <class K, class Matrix>
MOBMAN_CHAIN_INLINE Frame4 arm_columns_in_world(const MobileManipulator& model, const double* q, Matrix& J,
                                                         int first, BaseHeading& base) noexcept {
  const int n = dof<K::N>(model.arm());
  Eigen::Vector4d z[kCapacity<K::N>], o[kCapacity<K::N>];
  const Frame4 tip = run_in_world<K>(model, q, base, [&](int i, const Frame4& F) {
    if (i < n) {
      z[i] = F.c[2];
      o[i] = F.c[3];
    }
  });
  for (int i = 0; i < n; ++i) set_column(J, first + i, z[i], tip.c[3] - o[i]);
  return tip;
}

}  // namespace mobman::chain
