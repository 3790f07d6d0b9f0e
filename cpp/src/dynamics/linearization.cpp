#include "mobman/dynamics/linearization.hpp"

#include "mobman/dynamics/forward_dynamics.hpp"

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
  // One factorisation of M (3.144's A^0, symmetric positive definite) for
  // the 3n right-hand sides [dtau/dq, dtau/dqd, I].
  cholesky_factor(M);
  A.setZero(2 * n, 2 * n);
  B.setZero(2 * n, n);
  A.topRightCorner(n, n).setIdentity();
  for (int j = 0; j < n; ++j) {
    VectorJ c = -dq.col(j);
    cholesky_substitute(M, c);
    A.block(n, j, n, 1) = c;
    c = -dv.col(j);
    cholesky_substitute(M, c);
    A.block(n, n + j, n, 1) = c;
    c.setZero(n);
    c(j) = 1.0;
    cholesky_substitute(M, c);
    B.block(n, j, n, 1) = c;
  }
}

}  // namespace mobman
