#pragma once
// The smallest eigenvalue of a symmetric positive semi-definite 6 x 6 matrix
// that changes little from one call to the next (J J^T of a Jacobian along a
// trajectory, sampled at 1 kHz): Rayleigh-quotient iteration from the previous
// call's eigenvector, its result accepted only when certified (below), else
// Eigen's eigensolver. Allocation-free; the state is the last eigenvector.
#include <Eigen/Core>

namespace mobman {

class SmallestEigenvalue {
 public:
  using Matrix = Eigen::Matrix<double, 6, 6>;
  using Vector = Eigen::Matrix<double, 6, 1>;

  // lambda_min(A), A symmetric positive semi-definite. An iterate's Rayleigh
  // quotient rho of a unit vector v is an upper bound of lambda_min; it is
  // returned when A - (rho - t) I is positive definite (every pivot of its
  // L D L^T, math/ldlt.hpp, is positive: Sylvester), a lower bound rho - t
  // with t = 1e-9 rho + 1e-13 trace(A). So the result is within
  // 1e-9 rho + 1e-13 trace(A) of lambda_min, whichever path produced it.
  double operator()(const Matrix& A) noexcept;
  // Rayleigh-quotient iterations of the last call; -1: the eigensolver's result.
  int iterations() const noexcept { return iterations_; }

 private:
  double solve_exactly(const Matrix& A) noexcept;

  Vector v_ = Vector::Zero();
  bool warm_ = false;
  int iterations_ = -1;
};

}  // namespace mobman
