#include "mobman/math/smallest_eigenvalue.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>


namespace mobman {
namespace {

// True when A - shift I is positive definite: every eigenvalue of A is above shift.
bool above(const SmallestEigenvalue::Matrix& A, double shift) noexcept {
  SmallestEigenvalue::Matrix S = A;
  S.diagonal().array() -= shift;
  const Eigen::LLT<SmallestEigenvalue::Matrix> llt(S);
  return llt.info() == Eigen::Success && llt.matrixLLT().diagonal().minCoeff() > 0.0;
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
    const Vector w = Eigen::LDLT<Matrix>(S).solve(v);  // (A - rho I) w = v: v's eigen-component amplified
    const double norm = w.norm();
    if (!(norm > 0.0 && std::isfinite(norm))) break;
    v = w / norm;
  }
  return solve_exactly(A);
}

}  // namespace mobman
