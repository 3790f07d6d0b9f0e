#include "mobman/dynamics/linearization.hpp"

#include "mobman/dynamics/forward_dynamics.hpp"
#include "mobman/math/cholesky.hpp"

namespace mobman {

void linearize(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& qdd, StateMatrix& A,
               InputMatrix& B, const Environment& env, std::optional<FrictionModel> friction) noexcept {
  const int n = model.dof();
  MatrixJ dq, dv, M;
  rnea_derivatives(model, q, qd, qdd, dq, dv, M, env);
  if (friction) {
    VectorJ dF;
    friction_derivative(model, qd, dF, *friction);
    dv.diagonal() += dF;
  }
  // One factorisation of M (3.144's A^0, symmetric positive definite) and
  // one substitution for the 3n right-hand sides [-dtau/dq, -dtau/dqd, I].
  cholesky_factor(M);
  RightHandSides X(n, 3 * n);
  X << -dq, -dv, MatrixJ::Identity(n, n);
  cholesky_substitute_rows(M, X);
  A.setZero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomRows(n) = X.leftCols(2 * n);
  B.setZero(2 * n, n);
  B.bottomRows(n) = X.rightCols(n);
}

}  // namespace mobman
