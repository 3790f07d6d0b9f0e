#include "mobman/math/smallest_eigenvalue.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "mobman/math/ldlt.hpp"

namespace mobman {
namespace {

// True when A - shift I is positive definite: every eigenvalue of A is above shift.
bool above(const SmallestEigenvalue::Matrix& A, double shift) noexcept {
  SmallestEigenvalue::Matrix S = A;
  S.diagonal().array() -= shift;
  const Ldlt<6> ldlt(S);
  return ldlt.ok() && ldlt.pivots().minCoeff() > 0.0;  // Sylvester
}

}  // namespace

double SmallestEigenvalue::solve_exactly(const Matrix& A) noexcept {
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(A);
  iterations_ = -1;
  warm_ = eig.info() == Eigen::Success;
  if (warm_) v_ = eig.eigenvectors().col(0);
  return eig.eigenvalues()(0);
}

double SmallestEigenvalue::operator()(const Matrix& A) noexcept {
  constexpr int kMaxIterations = 3;
  if (!warm_) return solve_exactly(A);
  const double width = 1e-13 * A.trace();
  Vector v = v_;
  for (int k = 0;; ++k) {
    const Vector Av = A * v;
    const double rho = v.dot(Av), t = 1e-9 * rho + width;
    // Certified once the residual is well inside the bracket (rho - t, rho]; the last period's vector
    // never is (A moved), so the first test is skipped.
    if (k > 0 && (Av - rho * v).norm() <= 0.1 * t && above(A, rho - t)) {
      v_ = v;
      iterations_ = k;
      return rho;
    }
    if (k == kMaxIterations) break;
    Matrix S = A;
    S.diagonal().array() -= rho;
    // (A - rho I) w = v: v's eigen-component amplified. Unpivoted: a factor that fails or is inaccurate
    // costs an iteration or the eigensolver, never a wrong result (the certificate decides).
    const Ldlt<6> ldlt(S);
    if (!ldlt.ok()) break;
    const Vector w = ldlt.solve(v);
    const double norm = w.norm();
    if (!(norm > 0.0 && std::isfinite(norm))) break;
    v = w / norm;
  }
  return solve_exactly(A);
}

}  // namespace mobman
