#include "mobman/dynamics/whole_body_mass_matrix.hpp"

#include <array>
#include <cassert>

#include "mobman/dynamics/mass_matrix.hpp"
#include "whole_body_links.hpp"

namespace mobman {

using namespace spatial;

void whole_body_mass_matrix(const MobileManipulator& model, const VectorRef& q, WholeBodyMassMatrix& M) noexcept {
  const int n = model.arm_dof();
  assert(q.size() == n + 3);
  MatrixJ Ma;
  mass_matrix(model.arm(), q.tail(n), Ma);
  M.resize(n + 3, n + 3);
  M.bottomRightCorner(n, n) = Ma;
  whole_body::LinksInBase links(model, q.tail(n));
  // Backward over the arm: the composite inertia of links j..n-1 in B, and the
  // base rows (f_x, f_y, n_z) of the force it needs for joint j's unit rate.
  BodyInertia composite;
  for (int j = n - 1; j >= 0; --j) {
    composite += links.inertia[static_cast<size_t>(j)];
    const Vector6d f = composite * links.axis[static_cast<size_t>(j)];
    M(0, 3 + j) = M(3 + j, 0) = f(0);
    M(1, 3 + j) = M(3 + j, 1) = f(1);
    M(2, 3 + j) = M(3 + j, 2) = f(5);
  }
  composite += model.base_inertia();
  // S_b^T I S_b for the planar motions e_x, e_y (linear) and e_z (angular).
  M.topLeftCorner<3, 3>() << composite.m, 0.0, -composite.h.y(),  //
      0.0, composite.m, composite.h.x(),                           //
      -composite.h.y(), composite.h.x(), composite.I(2, 2);
}

}  // namespace mobman
