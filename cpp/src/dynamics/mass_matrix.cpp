#include "mobman/dynamics/mass_matrix.hpp"

#include <array>
#include <cassert>

#include "link_frames.hpp"
#include "mobman/dynamics/spatial.hpp"

namespace mobman {

using namespace spatial;

namespace {

// Columns j..n-1 of F (below) moved from link j into link j-1 (X: link j in
// link j-1), F <- X* F: f <- R f, n <- R n + p x (R f). Stored by rows, so
// that the loop over the columns vectorises. Into link 0 (z_only) only the z
// moment is needed, (R n + p x R f).z.
template <int kCap>
inline void to_parent(const Pose& X, int j, int n, bool z_only, double (&Fn)[3][kCap],
                      double (&Ff)[3][kCap]) noexcept {
  const Matrix3d& R = X.R;
  const Vector3d& p = X.p;
  for (int i = j; i < n; ++i) {
    const double f0 = R(0, 0) * Ff[0][i] + R(0, 1) * Ff[1][i] + R(0, 2) * Ff[2][i];
    const double f1 = R(1, 0) * Ff[0][i] + R(1, 1) * Ff[1][i] + R(1, 2) * Ff[2][i];
    const double n2 = R(2, 0) * Fn[0][i] + R(2, 1) * Fn[1][i] + R(2, 2) * Fn[2][i] + p(0) * f1 - p(1) * f0;
    if (!z_only) {
      const double f2 = R(2, 0) * Ff[0][i] + R(2, 1) * Ff[1][i] + R(2, 2) * Ff[2][i];
      const double n0 = R(0, 0) * Fn[0][i] + R(0, 1) * Fn[1][i] + R(0, 2) * Fn[2][i] + p(1) * f2 - p(2) * f1;
      const double n1 = R(1, 0) * Fn[0][i] + R(1, 1) * Fn[1][i] + R(1, 2) * Fn[2][i] + p(2) * f0 - p(0) * f2;
      Ff[0][i] = f0, Ff[1][i] = f1, Ff[2][i] = f2;
      Fn[0][i] = n0, Fn[1][i] = n1;
    }
    Fn[2][i] = n2;
  }
}

// spatial::to_parent(X, B).I(2, 2) alone: with y = R h and r = R's row 2,
// r^T I r - 2 p_z (y_z + m p_z / 2) + 2 p.y + m |p|^2.
inline double zz_in_parent(const Pose& X, const BodyInertia& B) noexcept {
  const Vector3d r = X.R.row(2).transpose();
  const Vector3d& p = X.p;
  const Vector3d y = X.R * B.h;
  return r.dot(B.I * r) - 2.0 * p.z() * (y.z() + 0.5 * B.m * p.z()) + 2.0 * p.dot(y) + B.m * p.squaredNorm();
}

// The CRBA for the kernel K (link_frames.hpp: joint count fixed at compile
// time so that the loops unroll), all sines and cosines first, in one
// backward sweep: at link j the composite inertia Ic_j of links j..n-1 gives
// column j of F = Ic_i S_i (S_i = (e_z, 0): the force that accelerates
// subchain i by a unit qdd_i), whose z moment in link j is M_ji for every
// column i >= j; then Ic and all columns move into link j-1 together. Link
// frames: measured faster here than the base-frame CRBA (composite inertias
// as plain sums, entries as 6-vector dot products).
template <class K>
void crba(const ArmModel& model, const double* q, MatrixJ& M) noexcept {
  constexpr int kCap = chain::kCapacity<K::N>;
  const int n = chain::dof<K::N>(model);
  const chain::Trig<K::N> t(model, q);
  M.resize(n, n);
  double Fn[3][kCap], Ff[3][kCap];  // moment and force rows of F, link-j frame
  BodyInertia Ic = model.link_inertia(n - 1);
  M(0, 0) = Ic.I(2, 2);  // n = 1; otherwise overwritten at j = 1
  for (int j = n - 1; j > 0; --j) {
    Fn[0][j] = Ic.I(0, 2), Fn[1][j] = Ic.I(1, 2), Fn[2][j] = Ic.I(2, 2);
    Ff[0][j] = -Ic.h.y(), Ff[1][j] = Ic.h.x(), Ff[2][j] = 0.0;
    for (int i = j; i < n; ++i) M(j, i) = M(i, j) = Fn[2][i];
    const Pose X = rotate_z(model.joint(j).placement, t.c[j], t.s[j]);
    to_parent<kCap>(X, j, n, j == 1, Fn, Ff);
    if (j > 1) {
      Ic = spatial::to_parent(X, Ic);
      Ic += model.link_inertia(j - 1);
    } else {  // of Ic_0 only M_00 = Ic_0.I(2, 2) is needed
      M(0, 0) = model.link_inertia(0).I(2, 2) + zz_in_parent(X, Ic);
    }
  }
  for (int i = 1; i < n; ++i) M(0, i) = M(i, 0) = Fn[2][i];
}

}  // namespace

void mass_matrix(const ArmModel& model, const VectorRef& q, MatrixJ& M) noexcept {
  assert(q.size() == model.dof());
  chain::dispatch_dof(model, [&](auto K) { crba<decltype(K)>(model, q.data(), M); });
}

}  // namespace mobman
