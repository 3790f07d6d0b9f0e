#include "mobman/dynamics/forward_dynamics.hpp"

#include <array>
#include <cassert>
#include <cmath>

#include "link_frames.hpp"
#include "mobman/dynamics/mass_matrix.hpp"
#include "mobman/math/cholesky.hpp"
#include "mobman/spatial/inertia.hpp"

namespace mobman {

using namespace spatial;

namespace {

// Articulated-body inertia, as blocks of the angular/linear parts: the force
// {f, n} = {B^T w + C v, A w + B v} for a motion {v, w}.
struct ArticulatedInertia {
  Matrix3d A, B, C;
  explicit ArticulatedInertia(const BodyInertia& I) noexcept : A(I.I), B(skew(I.h)), C(I.m * Matrix3d::Identity()) {}
  ArticulatedInertia() noexcept : A(Matrix3d::Zero()), B(Matrix3d::Zero()), C(Matrix3d::Zero()) {}
  Force operator*(const Motion& m) const noexcept { return Force{B.transpose() * m.w + C * m.v, A * m.w + B * m.v}; }
  ArticulatedInertia& operator+=(const ArticulatedInertia& o) noexcept {
    A += o.A;
    B += o.B;
    C += o.C;
    return *this;
  }
};

// The articulated inertia that joint i passes on to its parent, Ia - U U^T / D
// with U = Ia S, D = S^T U (S = (e_z, 0)). It annihilates S: the row and
// column 2 of its A and the row 2 of its B are zero, so it is kept as the
// 2x2 block of A, the 2x3 block of B and C, and products and rotations skip
// those zeros.
struct PassedInertia {
  Eigen::Matrix2d A;
  Eigen::Matrix<double, 2, 3> B;
  Matrix3d C;
  // D_inv = 1 / D (one division per joint: a division costs ~10
  // multiplications).
  PassedInertia(const ArticulatedInertia& Ia, const Force& U, double D_inv) noexcept {
    const Eigen::Vector2d un = U.n.head<2>() * D_inv;
    A = Ia.A.topLeftCorner<2, 2>() - un * U.n.head<2>().transpose();
    B = Ia.B.topRows<2>() - un * U.f.transpose();
    C = Ia.C - (U.f * D_inv) * U.f.transpose();
  }
  Force operator*(const Motion& m) const noexcept {
    Force out;
    out.n << A * m.w.head<2>() + B * m.v, 0.0;
    out.f = B.transpose() * m.w.head<2>() + C * m.v;
    return out;
  }
};

// X^T Ib X: the inertia of the child's articulated body seen from the parent.
// With A, B, C rotated into the parent's axes (A and B through the first two
// columns of R only) and P = [p]x:
//   A' = A - B P + P B^T - P C P,  B' = B + P C,  C' = C,
// products by P as cross products (P^T = -P: B P has rows b_r x p, and
// P B^T = -(B P)^T).
ArticulatedInertia to_parent(const Pose& X, const PassedInertia& I) noexcept {
  ArticulatedInertia out;
  const Eigen::Matrix<double, 3, 2> R2 = X.R.leftCols<2>();
  const Matrix3d A = R2 * I.A * R2.transpose(), B = R2 * I.B * X.R.transpose(), C = X.R * I.C * X.R.transpose();
  const Vector3d& p = X.p;
  Matrix3d PC, BP, PCP;
  for (int k = 0; k < 3; ++k) PC.col(k) = p.cross(C.col(k));
  for (int r = 0; r < 3; ++r) {
    BP.row(r) = Vector3d(B.row(r).transpose()).cross(p).transpose();
    PCP.row(r) = Vector3d(PC.row(r).transpose()).cross(p).transpose();
  }
  out.A = A - BP - BP.transpose() - PCP;
  out.B = B + PC;
  out.C = C;
  return out;
}

// The ABA for the kernel K (link_frames.hpp: unrolled for a known joint
// count), all sines and cosines first.
template <class K>
void aba(const ArmModel& model, const double* q, const VectorRef& qd, const VectorRef& tau, VectorJ& qdd,
         const Environment& env) noexcept {
  constexpr int kCap = chain::kCapacity<K::N>;
  const int n = chain::dof<K::N>(model);
  const chain::Trig<K::N> t(model, q);
  std::array<Pose, kCap> X;
  std::array<Motion, kCap> c;   // velocity-product acceleration v_i x S qd_i
  std::array<ArticulatedInertia, kCap> IA;
  std::array<Force, kCap> pA;   // articulated bias force
  std::array<Force, kCap> U;    // IA_i S_i
  std::array<double, kCap> D_inv, u;  // 1 / S^T IA_i S, tau_i - S^T pA_i
  Motion v{env.base.linear_velocity, env.base.angular_velocity};
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    X[k] = rotate_z(model.joint(i).placement, t.c[i], t.s[i]);
    v = to_child(X[k], v);
    v.w.z() += qd(i);
    c[k] = Motion{cross_z(v.v) * qd(i), cross_z(v.w) * qd(i)};
    const BodyInertia& I = model.link_inertia(i);
    IA[k] = ArticulatedInertia(I);
    pA[k] = cross(v, I * v);
  }
  for (int i = n - 1; i >= 0; --i) {
    const auto k = static_cast<size_t>(i);
    const ArticulatedInertia& Ia = IA[k];
    U[k] = Force{Ia.B.row(2).transpose(), Ia.A.col(2)};
    D_inv[k] = 1.0 / U[k].n.z();
    u[k] = tau(i) - pA[k].n.z();
    if (i > 0) {
      const PassedInertia Ib(Ia, U[k], D_inv[k]);
      Force pb = pA[k];
      pb += Ib * c[k];
      const double s = u[k] * D_inv[k];
      pb.n += s * U[k].n;
      pb.f += s * U[k].f;
      IA[k - 1] += to_parent(X[k], Ib);
      pA[k - 1] += spatial::to_parent(X[k], pb);
    }
  }
  qdd.resize(n);
  Motion a{env.base.linear_acceleration - env.gravity, env.base.angular_acceleration};
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    a = to_child(X[k], a);
    a.w += c[k].w;
    a.v += c[k].v;
    qdd(i) = (u[k] - U[k].n.dot(a.w) - U[k].f.dot(a.v)) * D_inv[k];
    a.w.z() += qdd(i);
  }
}

}  // namespace

void forward_dynamics_aba(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
                          VectorJ& qdd, const Environment& env) noexcept {
  assert(q.size() == model.dof() && qd.size() == model.dof() && tau.size() == model.dof());
  chain::dispatch_dof(model, [&](auto K) { aba<decltype(K)>(model, q.data(), qd, tau, qdd, env); });
}

void forward_dynamics_cholesky(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
                               VectorJ& qdd, const Environment& env) noexcept {
  MatrixJ M;
  mass_matrix(model, q, M);
  VectorJ bias;
  const VectorJ zero = VectorJ::Zero(model.dof());
  rnea(model, q, qd, zero, bias, env);
  qdd = tau - bias;
  // M is positive definite for every valid model (validated inertias).
  cholesky_factor(M);
  cholesky_substitute(M, qdd);
}

void forward_dynamics(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
                      VectorJ& qdd, const Environment& env) noexcept {
  // Measured on the 7-DOF LWA3 (bench/RESULTS.md, portable build, one
  // interleaved run): CRBA + Cholesky ~660 ns, ABA ~700 ns. Longer chains:
  // ABA, whose cost grows as n instead of n^3.
  if (model.dof() <= 7)
    forward_dynamics_cholesky(model, q, qd, tau, qdd, env);
  else
    forward_dynamics_aba(model, q, qd, tau, qdd, env);
}

}  // namespace mobman
