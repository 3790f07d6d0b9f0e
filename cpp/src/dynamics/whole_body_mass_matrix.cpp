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
  ArmBaseForces arm;  // the arm's CRBA carried on into B through the mount
  mass_matrix(model.arm(), q.tail(n), M.bottomRightCorner(n, n), model.mount(), arm);
  // The columns' (f_x, f_y, n_z) in B are the coupling.
  M.block(0, 3, 1, n) = arm.columns.row(0);
  M.block(1, 3, 1, n) = arm.columns.row(1);
  M.block(2, 3, 1, n) = arm.columns.row(5);
  M.block(3, 0, n, 3) = M.block(0, 3, 3, n).transpose();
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
