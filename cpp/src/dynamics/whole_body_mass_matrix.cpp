#include "mobman/dynamics/whole_body_mass_matrix.hpp"

#include <array>
#include <cassert>

#include "mobman/dynamics/mass_matrix.hpp"
#include "whole_body_links.hpp"

namespace mobman {

using namespace spatial;

namespace {

// A is written when kMomentum (the column forces in B), M's base rows always.
template <bool kMomentum>
void crba(const MobileManipulator& model, const VectorRef& q, WholeBodyMassMatrix& M, MomentumMatrix* A) noexcept {
  const int n = model.arm_dof();
  assert(q.size() == n + 3);
  MatrixJ Ma;
  mass_matrix(model.arm(), q.tail(n), Ma);
  M.resize(n + 3, n + 3);
  M.bottomRightCorner(n, n) = Ma;
  const whole_body::LinksInBase links(model, q.tail(n));
  // Backward over the arm: the composite inertia of links j..n-1 in B, and the
  // force (f_x, f_y, n_z rows: M's) it needs for joint j's unit acceleration.
  BodyInertia composite;
  for (int j = n - 1; j >= 0; --j) {
    composite += links.inertia[static_cast<size_t>(j)];
    const Vector6d f = composite * links.axis[static_cast<size_t>(j)];
    M(0, 3 + j) = M(3 + j, 0) = f(0);
    M(1, 3 + j) = M(3 + j, 1) = f(1);
    M(2, 3 + j) = M(3 + j, 2) = f(5);
    if constexpr (kMomentum) A->col(3 + j) = f;
  }
  composite += model.base_inertia();
  // The whole robot's inertia times the planar motions e_x, e_y (linear) and e_z (angular).
  for (int k = 0; k < 3; ++k) {
    const Vector6d f = composite * Vector6d::Unit(k < 2 ? k : 5);
    M(0, k) = f(0), M(1, k) = f(1), M(2, k) = f(5);
    if constexpr (kMomentum) A->col(k) = f;
  }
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
