#include "mobman/dynamics/mass_matrix.hpp"

#include <array>
#include <cassert>
#include <cmath>

#include "mobman/dynamics/spatial.hpp"

namespace mobman {

using namespace spatial;

void mass_matrix(const ArmModel& model, const VectorRef& q, MatrixJ& M) noexcept {
  assert(q.size() == model.dof());
  const int n = model.dof();
  std::array<Pose, kMaxDof> X;
  std::array<BodyInertia, kMaxDof> Ic;  // composite inertia of links i..n-1, link-i frame
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    X[k] = rotate_z(model.joint(i).placement, std::cos(q(i)), std::sin(q(i)));
    Ic[k] = body_inertia(model.joint(i).link);
  }
  for (int i = n - 1; i > 0; --i) Ic[static_cast<size_t>(i - 1)] += to_parent(X[static_cast<size_t>(i)], Ic[static_cast<size_t>(i)]);
  M.resize(n, n);
  for (int i = 0; i < n; ++i) {
    const BodyInertia& B = Ic[static_cast<size_t>(i)];
    // F = Ic_i S_i with S_i = (e_z, 0): the force that accelerates the
    // subchain by a unit qdd_i; its z moment in link j's frame is M_ji.
    Force F{B.I.col(2), cross_z(B.h) * -1.0};
    M(i, i) = F.n.z();
    for (int j = i - 1; j >= 0; --j) {
      F = to_parent(X[static_cast<size_t>(j + 1)], F);
      M(j, i) = M(i, j) = F.n.z();
    }
  }
}

}  // namespace mobman
