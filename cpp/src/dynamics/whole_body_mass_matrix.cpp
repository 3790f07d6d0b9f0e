#include "mobman/dynamics/whole_body_mass_matrix.hpp"

#include <cassert>

#include "mobman/dynamics/mass_matrix.hpp"

namespace mobman {

using namespace spatial;

namespace {

// A is written when kMomentum (the column forces in B), M's base rows always.
template <bool kMomentum>
void crba(const MobileManipulator& model, const VectorRef& q, WholeBodyMassMatrix& M, MomentumMatrix* A) noexcept {
  const int n = model.arm_dof();
  assert(q.size() == n + 3);
  M.resize(n + 3, n + 3);
  ArmBaseForces arm;  // the arm's CRBA carried on into B through the mount (for M alone: its planar rows)
  mass_matrix(model.arm(), q.tail(n), M.bottomRightCorner(n, n), model.mount(), arm,
              kMomentum ? ArmBaseRows::kAll : ArmBaseRows::kPlanar);
  // The columns' (f_x, f_y, n_z) in B are the coupling.
  for (int i = 0; i < n; ++i) {
    const double* column = arm.columns.col(i).data();
    M(0, 3 + i) = M(3 + i, 0) = column[0];
    M(1, 3 + i) = M(3 + i, 1) = column[1];
    M(2, 3 + i) = M(3 + i, 2) = column[5];
  }
  if constexpr (kMomentum) A->rightCols(n) = arm.columns;
  BodyInertia composite = arm.composite;
  composite += model.base_inertia();
  // S_b^T I S_b for the planar motions e_x, e_y (linear) and e_z (angular).
  M.topLeftCorner<3, 3>() << composite.m, 0.0, -composite.h.y(),  //
      0.0, composite.m, composite.h.x(),                           //
      -composite.h.y(), composite.h.x(), composite.I(2, 2);
  if constexpr (kMomentum)
    for (int k = 0; k < 3; ++k) A->col(k) = composite * Vector6d::Unit(k < 2 ? k : 5);
}

}  // namespace

void whole_body_mass_matrix(const MobileManipulator& model, const VectorRef& q, WholeBodyMassMatrix& M) noexcept {
  crba<false>(model, q, M, nullptr);
}

void whole_body_mass_matrix(const MobileManipulator& model, const VectorRef& q, WholeBodyMassMatrix& M,
                            MomentumMatrix& A) noexcept {
  A.resize(6, model.arm_dof() + 3);
  crba<true>(model, q, M, &A);
}

}  // namespace mobman
