#include "mobman/dynamics/mass_matrix.hpp"

#include <array>
#include <cassert>

#include "link_frames.hpp"
#include "mobman/spatial/inertia.hpp"

namespace mobman {

using namespace spatial;

namespace {

// The rotation R = R0 Rz(q) of link j in link j-1 (R0 = P.R, joint j's
// placement) applied to 3-vectors: for placements about x (ArmModel::
// placements_rotate_about_x) as Rz then Rx(alpha), 8 multiplications and
// nothing to form per joint (the column loop still vectorises over the
// columns: 208 -> 180 ns against the dense R); otherwise the dense product.
template <class K>
struct LinkRotation {
  double c, s, ca, sa;
  Matrix3d R;
  LinkRotation(const Pose& P, double c_, double s_) noexcept : c(c_), s(s_) {
    if constexpr (K::kAboutX)
      ca = P.R(1, 1), sa = P.R(2, 1);
    else
      R = rotate_z(P, c, s).R;
  }
  void apply(double x0, double x1, double x2, double& y0, double& y1, double& y2) const noexcept {
    if constexpr (K::kAboutX) {
      const double a1 = s * x0 + c * x1;
      y0 = c * x0 - s * x1;
      y1 = ca * a1 - sa * x2;
      y2 = sa * a1 + ca * x2;
    } else {
      y0 = R(0, 0) * x0 + R(0, 1) * x1 + R(0, 2) * x2;
      y1 = R(1, 0) * x0 + R(1, 1) * x1 + R(1, 2) * x2;
      y2 = R(2, 0) * x0 + R(2, 1) * x1 + R(2, 2) * x2;
    }
  }
};

// Columns j..n-1 of F (below) moved from link j into link j-1 (X = Trans(p)
// R: link j in link j-1), F <- X* F: f <- R f, n <- R n + p x (R f). Stored
// by rows, so that the loop over the columns vectorises. Into link 0 (z_only)
// only the z moment is needed, (R n + p x R f).z.
template <class K, int kCap>
inline void to_parent(const LinkRotation<K>& R, const Vector3d& p, int j, int n, bool z_only,
                      double (&Fn)[3][kCap], double (&Ff)[3][kCap]) noexcept {
  for (int i = j; i < n; ++i) {
    double f0, f1, f2, n0, n1, n2;
    R.apply(Ff[0][i], Ff[1][i], Ff[2][i], f0, f1, f2);
    R.apply(Fn[0][i], Fn[1][i], Fn[2][i], n0, n1, n2);
    Fn[2][i] = n2 + p(0) * f1 - p(1) * f0;
    if (!z_only) {
      Ff[0][i] = f0, Ff[1][i] = f1, Ff[2][i] = f2;
      Fn[0][i] = n0 + p(1) * f2 - p(2) * f1;
      Fn[1][i] = n1 + p(2) * f0 - p(0) * f2;
    }
  }
}

// The composite inertia of the sweep, a BodyInertia {m, h, I} with its
// entries as plain scalars (I kept symmetric, both halves written): the
// compiler keeps it in registers. As Eigen vectors (BodyInertia) its
// entries, written one by one by the structured rotations below, were read
// back as 2-wide packets (store-forwarding stalls): 203 -> 182 ns.
struct Composite {
  double m, h[3], I[3][3];

  explicit Composite(const BodyInertia& B) noexcept : m(B.m) {
    for (int r = 0; r < 3; ++r) {
      h[r] = B.h(r);
      for (int k = 0; k < 3; ++k) I[r][k] = B.I(r, k);
    }
  }
  Composite& operator+=(const BodyInertia& B) noexcept {
    m += B.m;
    for (int r = 0; r < 3; ++r) {
      h[r] += B.h(r);
      for (int k = 0; k < 3; ++k) I[r][k] += B.I(r, k);
    }
    return *this;
  }

  // Rotated in the plane of axes (A, B) by the angle whose cosine and sine
  // are c, s (about z: A, B = 0, 1; about x: 1, 2): I <- R I R^T, h <- R h.
  // On a symmetric I the plane block needs only the double angle,
  // (cos 2q, sin 2q) = (c^2 - s^2, 2 c s): 10 multiplications instead of 54.
  template <int A, int B>
  void rotate_in_plane(double c, double s) noexcept {
    constexpr int K = 3 - A - B;  // the rotation axis
    const double c2 = c * c - s * s, s2 = 2.0 * c * s;
    const double mean = 0.5 * (I[A][A] + I[B][B]), half = 0.5 * (I[A][A] - I[B][B]);
    const double iab = I[A][B], iak = I[A][K], ibk = I[B][K];
    const double u = half * c2 - iab * s2;
    I[A][A] = mean + u;
    I[B][B] = mean - u;
    I[A][B] = I[B][A] = half * s2 + iab * c2;
    I[A][K] = I[K][A] = c * iak - s * ibk;
    I[B][K] = I[K][B] = s * iak + c * ibk;
    const double ha = h[A], hb = h[B];
    h[A] = c * ha - s * hb;
    h[B] = s * ha + c * hb;
  }

  // Rotated by a general R: I <- R I R^T, h <- R h.
  void rotate(const Matrix3d& R) noexcept {
    const Matrix3d J = R * Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&I[0][0]) * R.transpose();
    const Vector3d y = R * Eigen::Map<const Vector3d>(h);
    for (int r = 0; r < 3; ++r) {
      h[r] = y(r);
      for (int k = 0; k < 3; ++k) I[r][k] = J(r, k);
    }
  }

  // The origin moved to -p, axes kept (spatial::to_parent(Trans(p), .)):
  // with y = h, I <- I + (2 p.y + m |p|^2) 1 - (w p^T + p w^T), w = y + m p / 2;
  // h <- y + m p.
  void shift(const Vector3d& p) noexcept {
    double w[3], d = 0.0;
    for (int r = 0; r < 3; ++r) {
      w[r] = h[r] + 0.5 * m * p(r);
      d += p(r) * (2.0 * h[r] + m * p(r));
      h[r] += m * p(r);
    }
    for (int r = 0; r < 3; ++r)
      for (int k = r; k < 3; ++k) I[r][k] = I[k][r] = I[r][k] - (w[r] * p(k) + p(r) * w[k]) + (r == k ? d : 0.0);
  }

  // Into link j-1 from link j, X = Trans(p) R0 Rz(q) (P = joint j's
  // placement, R0 = P.R): the rotation about the joint axis first, then R0
  // (about x for DH-like placements, ArmModel::placements_rotate_about_x;
  // dense otherwise), then the shift.
  template <class K>
  void to_parent(const Pose& P, double c, double s) noexcept {
    rotate_in_plane<0, 1>(c, s);
    if constexpr (K::kAboutX)
      rotate_in_plane<1, 2>(P.R(1, 1), P.R(2, 1));
    else
      rotate(P.R);
    shift(P.p);
  }
};

// The parts of the columns (link-0 frame, by rows) and of Ic_0 that a planar
// base reads (ArmBaseRows::kPlanar), moved into the parent frame by X: rows
// f_x, f_y and n_z of the columns; m, h and the zz entry of
// spatial::to_parent(X, Ic_0), r_z^T I r_z + 2 p.y + m |p|^2 - 2 w_z p_z
// (r_z = R's row z, y = R h, w = y + m p / 2). A third of the full transform's
// flops.
template <int kCap>
void planar_rows_to_parent(const Pose& X, int n, const double (&Fn)[3][kCap], const double (&Ff)[3][kCap],
                           const Composite& Ic, ArmBaseForces& out) noexcept {
  const Matrix3d& R = X.R;
  const Vector3d& p = X.p;
  for (int i = 0; i < n; ++i) {
    const double fx = R(0, 0) * Ff[0][i] + R(0, 1) * Ff[1][i] + R(0, 2) * Ff[2][i];
    const double fy = R(1, 0) * Ff[0][i] + R(1, 1) * Ff[1][i] + R(1, 2) * Ff[2][i];
    const double nz = R(2, 0) * Fn[0][i] + R(2, 1) * Fn[1][i] + R(2, 2) * Fn[2][i];
    double* col = out.columns.col(i).data();
    col[0] = fx, col[1] = fy;
    col[5] = nz + p(0) * fy - p(1) * fx;
  }
  double y[3], rIr = 0.0;
  for (int r = 0; r < 3; ++r) {
    y[r] = R(r, 0) * Ic.h[0] + R(r, 1) * Ic.h[1] + R(r, 2) * Ic.h[2];
    for (int k = 0; k < 3; ++k) rIr += R(2, r) * Ic.I[r][k] * R(2, k);
  }
  out.composite.m = Ic.m;
  out.composite.h << y[0] + Ic.m * p(0), y[1] + Ic.m * p(1), y[2] + Ic.m * p(2);
  const double w_z = y[2] + 0.5 * Ic.m * p(2);
  out.composite.I(2, 2) =
      rIr + 2.0 * (p(0) * y[0] + p(1) * y[1] + p(2) * y[2]) + Ic.m * p.squaredNorm() - 2.0 * w_z * p(2);
}

// The CRBA for the kernel K (chain.hpp's dispatch: joint count fixed at
// compile time so that the loops unroll; placements about x or general), all
// sines and cosines first, in one backward sweep: at link j the composite
// inertia Ic_j of links j..n-1 gives column j of F = Ic_i S_i (S_i = (e_z, 0): the force that accelerates
// subchain i by a unit qdd_i), whose z moment in link j is M_ji for every
// column i >= j; then Ic and all columns move into link j-1 together. Link
// frames: measured faster here than the base-frame CRBA (composite inertias
// as plain sums, entries as 6-vector dot products). M does not depend on q_0
// (the chain's rotation about the base z axis): its sine and cosine are not
// taken (187 -> 180 ns).
// With kBase, also the columns' forces and Ic_0 expressed in the frame in
// which the arm's base has pose `parent` (BaseForces); with kPlanar only the
// parts a planar base reads (ArmBaseRows).
// M: n x n, written entry by entry (a MatrixJ, or the arm's block of a larger matrix).
template <class K, bool kBase, bool kPlanar, class Out>
void crba(const ArmModel& model, const double* q, Out&& M, const Pose* parent, ArmBaseForces* out) noexcept {
  constexpr int kCap = chain::kCapacity<K::N>;
  const int n = chain::dof<K::N>(model);
  double s[kCap], c[kCap];
  if constexpr (kBase)
    sincos_all(q, n, s, c);
  else
    sincos_all(q + 1, n - 1, s + 1, c + 1);
  double Fn[3][kCap], Ff[3][kCap];  // moment and force rows of F, link-j frame
  Composite Ic(model.link_inertia(n - 1));
  // Unrolled for the compile-time joint counts (j constant in each copy: the
  // column loops get fixed lengths, z_only folds away): 181 -> 167 ns.
#pragma GCC unroll 12
  for (int j = n - 1; j > 0; --j) {
    Fn[0][j] = Ic.I[0][2], Fn[1][j] = Ic.I[1][2], Fn[2][j] = Ic.I[2][2];
    Ff[0][j] = -Ic.h[1], Ff[1][j] = Ic.h[0], Ff[2][j] = 0.0;
    for (int i = j; i < n; ++i) M(j, i) = M(i, j) = Fn[2][i];
    const Pose& P = model.joint(j).placement;
    to_parent<K, kCap>(LinkRotation<K>(P, c[j], s[j]), P.p, j, n, j == 1 && !kBase, Fn, Ff);
    Ic.to_parent<K>(P, c[j], s[j]);  // at j = 1 only M_00 = Ic_0.I(2, 2) is used
    Ic += model.link_inertia(j - 1);
  }
  M(0, 0) = Ic.I[2][2];  // Ic_0
  for (int i = 1; i < n; ++i) M(0, i) = M(i, 0) = Fn[2][i];
  if constexpr (kBase) {
    Fn[0][0] = Ic.I[0][2], Fn[1][0] = Ic.I[1][2], Fn[2][0] = Ic.I[2][2];
    Ff[0][0] = -Ic.h[1], Ff[1][0] = Ic.h[0], Ff[2][0] = 0.0;
    // Link 0 in the parent frame, X = parent P_0 Rz(q_0): every column and Ic_0 moved there.
    const Pose X = *parent * rotate_z(model.joint(0).placement, c[0], s[0]);
    out->columns.resize(6, n);
    if constexpr (kPlanar) {
      planar_rows_to_parent(X, n, Fn, Ff, Ic, *out);
      return;
    }
    const Matrix3d& R = X.R;
    const Vector3d& p = X.p;
    for (int i = 0; i < n; ++i) {
      double f[3], m[3];
      for (int r = 0; r < 3; ++r) {
        f[r] = R(r, 0) * Ff[0][i] + R(r, 1) * Ff[1][i] + R(r, 2) * Ff[2][i];
        m[r] = R(r, 0) * Fn[0][i] + R(r, 1) * Fn[1][i] + R(r, 2) * Fn[2][i];
      }
      double* col = out->columns.col(i).data();
      col[0] = f[0], col[1] = f[1], col[2] = f[2];
      col[3] = m[0] + p(1) * f[2] - p(2) * f[1];
      col[4] = m[1] + p(2) * f[0] - p(0) * f[2];
      col[5] = m[2] + p(0) * f[1] - p(1) * f[0];
    }
    BodyInertia arm;
    arm.m = Ic.m;
    arm.h = Eigen::Map<const Vector3d>(Ic.h);
    arm.I = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&Ic.I[0][0]);
    out->composite = spatial::to_parent(X, arm);
  }
}

}  // namespace

void mass_matrix(const ArmModel& model, const VectorRef& q, MatrixJ& M) noexcept {
  assert(q.size() == model.dof());
  M.resize(model.dof(), model.dof());
  chain::dispatch(model, [&](auto K) { crba<decltype(K), false, false>(model, q.data(), M, nullptr, nullptr); });
}

void mass_matrix(const ArmModel& model, const VectorRef& q, ArmMassBlock M, const Pose& parent,
                 ArmBaseForces& base, ArmBaseRows rows) noexcept {
  assert(q.size() == model.dof() && M.rows() == model.dof() && M.cols() == model.dof());
  chain::dispatch(model, [&](auto K) {
    if (rows == ArmBaseRows::kPlanar)
      crba<decltype(K), true, true>(model, q.data(), M, &parent, &base);
    else
      crba<decltype(K), true, false>(model, q.data(), M, &parent, &base);
  });
}

}  // namespace mobman
