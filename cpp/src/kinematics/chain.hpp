#pragma once
// Internal: the chain product T = P_0 Rz(q_1) P_1 ... Rz(q_n) P_n
// (arm_model.hpp) shared by forward_kinematics, joint_frames, jacobian and
// center_of_mass. Why it is shaped the way it is (each step measured in
// bench/bench_kinematics.cpp, figures in bench/RESULTS.md):
//  - all sines and cosines first, in one vectorised loop (sincos.hpp): libm's
//    sin/cos cost more than the rest of forward kinematics;
//  - placements of the form Trans(p) Rx(alpha) (DH tables, URDFs written from
//    them; ArmModel::placements_rotate_about_x) take a step that skips the
//    products by the zeros and ones of Rx: 18 3-vector operations instead of
//    12 + 36 for rotate-then-multiply (and bit-for-bit the same result);
//  - general placements: the step is grouped as T_i = T_{i-1} (Rz(q_i) P_i):
//    the 12 numbers of A_i = Rz(q_i) P_i depend only on q_i and the model, so
//    they are off the dependency chain, and T_{i-1} A_i is 3 dependent
//    multiply-adds deep instead of 5 for (T_{i-1} Rz(q_i)) P_i;
//  - frames are kept as four 4-vectors (axes with a 0, origin with a 1), so
//    T A is 12 independent 4-wide multiply-adds (SSE2: 2 lanes, AVX: 4);
//  - the number of joints is a template parameter (7 and 6 dispatched at run
//    time, 0 = any, up to kMaxDof) so that the loops unroll.
// Results differ from the plain Pose product only by rounding (< 1e-15, tested).
#include <Eigen/Core>
#include <type_traits>

#include "mobman/kinematics/forward_kinematics.hpp"
#include "mobman/math/sincos.hpp"

// The steps are small and called in unrolled loops: inline them always (GCC
// otherwise calls times_rz_rx, and the frame goes through memory each step).
#if defined(__GNUC__)
#define MOBMAN_CHAIN_INLINE inline __attribute__((always_inline))
#else
#define MOBMAN_CHAIN_INLINE inline
#endif

namespace mobman::chain {

// Homogeneous transform by columns: c[0..2] the axes (4th entry 0), c[3] the
// origin (4th entry 1).
struct Frame4 {
  Eigen::Vector4d c[4];

  static MOBMAN_CHAIN_INLINE Frame4 from(const Pose& P) noexcept {
    Frame4 F;
    for (int k = 0; k < 3; ++k) F.c[k] << P.R.col(k), 0.0;
    F.c[3] << P.p, 1.0;
    return F;
  }
  MOBMAN_CHAIN_INLINE Pose pose() const noexcept {
    Pose P;
    for (int k = 0; k < 3; ++k) P.R.col(k) = c[k].head<3>();
    P.p = c[3].head<3>();
    return P;
  }
};

// Top 3x4 block of A = Rz(q) P, by columns: a[j][k] = A(k, j).
struct Step {
  double a[4][3];
};

MOBMAN_CHAIN_INLINE Step rz_times(double c, double s, const Pose& P) noexcept {
  Step A;
  for (int j = 0; j < 4; ++j) {
    const double x = j < 3 ? P.R(0, j) : P.p(0), y = j < 3 ? P.R(1, j) : P.p(1);
    A.a[j][0] = c * x - s * y;
    A.a[j][1] = s * x + c * y;
    A.a[j][2] = j < 3 ? P.R(2, j) : P.p(2);
  }
  return A;
}

MOBMAN_CHAIN_INLINE Frame4 times(const Frame4& T, const Step& A) noexcept {
  Frame4 out;
  for (int j = 0; j < 4; ++j) out.c[j] = T.c[0] * A.a[j][0] + T.c[1] * A.a[j][1] + T.c[2] * A.a[j][2];
  out.c[3] += T.c[3];
  return out;
}

// T Rz(q) P for P = Trans(p) Rx(alpha) (first row and column of P.R are e_x):
// the new x axis is T's rotated one, y and z mix T's rotated y with z.
MOBMAN_CHAIN_INLINE Frame4 times_rz_rx(const Frame4& T, double c, double s, const Pose& P) noexcept {
  Frame4 out;
  const Eigen::Vector4d x = c * T.c[0] + s * T.c[1];  // axes of T Rz(q)
  const Eigen::Vector4d y = c * T.c[1] - s * T.c[0];
  out.c[0] = x;
  out.c[1] = y * P.R(1, 1) + T.c[2] * P.R(2, 1);
  out.c[2] = y * P.R(1, 2) + T.c[2] * P.R(2, 2);
  out.c[3] = x * P.p(0) + y * P.p(1) + T.c[2] * P.p(2) + T.c[3];
  return out;
}

// T * x for a point x (3 multiply-adds; the 4th entry comes out as 1).
MOBMAN_CHAIN_INLINE Eigen::Vector4d times(const Frame4& T, const Eigen::Vector3d& x) noexcept {
  return T.c[0] * x(0) + T.c[1] * x(1) + T.c[2] * x(2) + T.c[3];
}

// Column i of a Jacobian (rows: linear, angular) for joint axis z and
// d = tip origin - joint origin, both with a 4th entry 0: v = z x d (seed
// 3.16 for revolute joints), w = z.
template <class Matrix>
MOBMAN_CHAIN_INLINE void set_column(Matrix& J, int i, const Eigen::Vector4d& z, const Eigen::Vector4d& d) noexcept {
  J.col(i).template head<3>() = z.cross3(d).template head<3>();
  J.col(i).template tail<3>() = z.template head<3>();
}

// Compile-time joint count N (0: the model's, at run time) and capacity.
template <int N>
inline int dof(const ArmModel& model) noexcept {
  return N > 0 ? N : model.dof();
}
template <int N>
inline constexpr int kCapacity = N > 0 ? N : kMaxDof;

// Sines and cosines of q.
template <int N>
struct Trig {
  double s[kCapacity<N>], c[kCapacity<N>];
  Trig(const ArmModel& model, const double* q) noexcept { sincos_all(q, dof<N>(model), s, c); }
};

// Placement P_i (i = 0..n): joint i+1's frame in link i, P_n the tip.
MOBMAN_CHAIN_INLINE const Pose& placement(const ArmModel& model, int i) noexcept {
  return i < model.dof() ? model.joint(i).placement : model.tip_placement();
}

// Which kernel: N joints (0: the model's count, at run time), placements
// about x (ArmModel::placements_rotate_about_x) or general.
template <int N_, bool AboutX_>
struct Kernel {
  static constexpr int N = N_;
  static constexpr bool kAboutX = AboutX_;
};

// F_{i-1} Rz(q_i) P_i.
template <class K>
MOBMAN_CHAIN_INLINE Frame4 step(const Frame4& F, double c, double s, const Pose& P) noexcept {
  if constexpr (K::kAboutX)
    return times_rz_rx(F, c, s, P);
  else
    return times(F, rz_times(c, s, P));
}

// Runs the chain and calls on_frame(i, F_i) for i = 0..n, F_i = P_0 Rz(q_1)
// ... Rz(q_i) P_i (joint i+1's frame, F_n the tip); returns F_n.
template <class K, class OnFrame>
MOBMAN_CHAIN_INLINE Frame4 run(const ArmModel& model, const double* q, OnFrame&& on_frame) noexcept {
  const int n = dof<K::N>(model);
  const Trig<K::N> t(model, q);
  Frame4 F = Frame4::from(model.joint(0).placement);
  on_frame(0, F);
  for (int i = 0; i < n; ++i) {
    F = step<K>(F, t.c[i], t.s[i], placement(model, i + 1));
    on_frame(i + 1, F);
  }
  return F;
}

// f(K{}) with a kernel of placements about x or not (kAboutX) for this
// model's joint count: unrolled for 7 joints (the LWA3) and 6, any count up
// to kMaxDof otherwise.
template <bool kAboutX, class F>
inline decltype(auto) dispatch_joint_count(const ArmModel& model, F&& f) noexcept {
  switch (model.dof()) {
    case 7:
      return f(Kernel<7, kAboutX>{});
    case 6:
      return f(Kernel<6, kAboutX>{});
    default:
      return f(Kernel<0, kAboutX>{});
  }
}

// f(K{}) with the kernel for this model: for placements about x as
// dispatch_joint_count; otherwise unrolled for 7 joints only.
template <class F>
inline decltype(auto) dispatch(const ArmModel& model, F&& f) noexcept {
  if (model.placements_rotate_about_x()) return dispatch_joint_count<true>(model, f);
  if (model.dof() == 7) return f(Kernel<7, false>{});
  return f(Kernel<0, false>{});
}

}  // namespace mobman::chain
