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
  for (int j = n - 1;; --j) {
    Fn[0][j] = Ic.I(0, 2), Fn[1][j] = Ic.I(1, 2), Fn[2][j] = Ic.I(2, 2);
    Ff[0][j] = -Ic.h.y(), Ff[1][j] = Ic.h.x(), Ff[2][j] = 0.0;
    for (int i = j; i < n; ++i) M(j, i) = M(i, j) = Fn[2][i];
    if (j == 0) break;
    const Pose X = rotate_z(model.joint(j).placement, t.c[j], t.s[j]);
    to_parent<kCap>(X, j, n, j == 1, Fn, Ff);
    Ic = spatial::to_parent(X, Ic);
    Ic += model.link_inertia(j - 1);
  }
}

}  // namespace

void mass_matrix(const ArmModel& model, const VectorRef& q, MatrixJ& M) noexcept {
  assert(q.size() == model.dof());
  chain::dispatch_dof(model, [&](auto K) { crba<decltype(K)>(model, q.data(), M); });
}

}  // namespace mobman
