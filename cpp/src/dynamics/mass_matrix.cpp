#include "mobman/dynamics/mass_matrix.hpp"

#include <array>
#include <cassert>

#include "link_frames.hpp"
#include "mobman/dynamics/spatial.hpp"

namespace mobman {

using namespace spatial;

namespace {

// The CRBA for the kernel K (link_frames.hpp: joint count fixed at compile
// time so that the loops unroll), all sines and cosines first. Link frames:
// measured faster here than the base-frame CRBA (composite inertias as plain
// sums, entries as 6-vector dot products).
template <class K>
void crba(const ArmModel& model, const double* q, MatrixJ& M) noexcept {
  constexpr int kCap = chain::kCapacity<K::N>;
  const int n = chain::dof<K::N>(model);
  const chain::Trig<K::N> t(model, q);
  std::array<Pose, kCap> X;
  std::array<BodyInertia, kCap> Ic;  // composite inertia of links i..n-1, link-i frame
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    X[k] = rotate_z(model.joint(i).placement, t.c[i], t.s[i]);
    Ic[k] = body_inertia(model.joint(i).link);
  }
  for (int i = n - 1; i > 0; --i) Ic[static_cast<size_t>(i - 1)] += to_parent(X[static_cast<size_t>(i)], Ic[static_cast<size_t>(i)]);
  M.resize(n, n);
  for (int i = 0; i < n; ++i) {
    const BodyInertia& B = Ic[static_cast<size_t>(i)];
    // F = Ic_i S_i with S_i = (e_z, 0): the force that accelerates the
    // subchain by a unit qdd_i; its z moment in link j's frame is M_ji.
    Force F{B.I.col(2), Vector3d(-B.h.y(), B.h.x(), 0.0)};
    M(i, i) = F.n.z();
    for (int j = i - 1; j >= 1; --j) {
      F = to_parent(X[static_cast<size_t>(j + 1)], F);
      M(j, i) = M(i, j) = F.n.z();
    }
    if (i > 0) {  // into link 0 only the z moment is needed: (R n + p x R f).z
      const Pose& X1 = X[1];
      const double fx = X1.R.row(0).dot(F.f), fy = X1.R.row(1).dot(F.f);
      M(0, i) = M(i, 0) = X1.R.row(2).dot(F.n) + X1.p.x() * fy - X1.p.y() * fx;
    }
  }
}

}  // namespace

void mass_matrix(const ArmModel& model, const VectorRef& q, MatrixJ& M) noexcept {
  assert(q.size() == model.dof());
  chain::dispatch_dof(model, [&](auto K) { crba<decltype(K)>(model, q.data(), M); });
}

}  // namespace mobman
