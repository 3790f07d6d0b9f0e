#pragma once
// P A = L U of a fixed-size square matrix with partial (row) pivoting: L unit
// lower triangular, U upper. For the 6 x 6 J_A of the reduced-gradient
// resolver (control/whole_body/whole_body_resolver.hpp), which needs J_A^-1
// against several right-hand sides and the reciprocal condition number:
// Eigen's PartialPivLU solves through out-of-line kernels of run-time size and
// estimates rcond with several more solves (0.55 us for what rg needs, against
// 0.15 us here, bench/RESULTS.md); with the explicit inverse, rcond is exact.
// Header-only so that the loops unroll into the caller; noexcept, no
// allocation.
#include <Eigen/Core>
#include <cmath>

#include "mobman/math/unroll.hpp"

namespace mobman {

template <int N>
class PartialPivLu {
 public:
  using Matrix = Eigen::Matrix<double, N, N>;

  PartialPivLu() = default;
  explicit PartialPivLu(const Matrix& A) noexcept { compute(A); }

  // False (and solve_in_place() must not be used) when A is singular: a pivot
  // is zero, or not finite.
  bool compute(const Matrix& A) noexcept {
    factor_ = A;
    ok_ = false;
    MOBMAN_UNROLL
    for (int j = 0; j < N; ++j) {
      int p = j;
      MOBMAN_UNROLL
      for (int i = j + 1; i < N; ++i)
        if (std::abs(factor_(i, j)) > std::abs(factor_(p, j))) p = i;
      rows_[j] = p;
      if (p != j) factor_.row(j).swap(factor_.row(p));
      const double d = factor_(j, j);
      if (!(std::isfinite(d) && d != 0.0)) return false;
      const double r = 1.0 / d;
      inverse_pivots_(j) = r;
      MOBMAN_UNROLL
      for (int i = j + 1; i < N; ++i) factor_(i, j) *= r;
      MOBMAN_UNROLL
      for (int k = j + 1; k < N; ++k)
        MOBMAN_UNROLL
        for (int i = j + 1; i < N; ++i) factor_(i, k) -= factor_(i, j) * factor_(j, k);
    }
    ok_ = true;
    return true;
  }

  bool ok() const noexcept { return ok_; }

  // X <- A^-1 X (X has N rows), all columns at once.
  template <class Rhs>
  void solve_in_place(Eigen::MatrixBase<Rhs>& X) const noexcept {
    MOBMAN_UNROLL
    for (int j = 0; j < N; ++j)  // P X
      if (rows_[j] != j) X.row(j).swap(X.row(rows_[j]));
    MOBMAN_UNROLL
    for (int k = 0; k < N; ++k)  // L Y = P X
      MOBMAN_UNROLL
      for (int i = k + 1; i < N; ++i) X.row(i) -= factor_(i, k) * X.row(k);
    MOBMAN_UNROLL
    for (int k = N - 1; k >= 0; --k) {  // U X = Y
      X.row(k) *= inverse_pivots_(k);
      MOBMAN_UNROLL
      for (int i = 0; i < k; ++i) X.row(i) -= factor_(i, k) * X.row(k);
    }
  }

  Matrix inverse() const noexcept {
    Matrix X = Matrix::Identity();
    solve_in_place(X);
    return X;
  }

 private:
  Matrix factor_ = Matrix::Zero();  // strictly lower: L; upper: U
  Eigen::Matrix<double, N, 1> inverse_pivots_ = Eigen::Matrix<double, N, 1>::Zero();
  int rows_[N] = {};  // row j was swapped with rows_[j] at step j
  bool ok_ = false;
};

// 1 / (||A||_1 ||A^-1||_1), the reciprocal condition number in the 1-norm,
// from A and its inverse: exact, where Eigen's rcond() estimates it.
template <class Derived, class Inverse>
double reciprocal_condition(const Eigen::MatrixBase<Derived>& A, const Eigen::MatrixBase<Inverse>& A_inverse) noexcept {
  const double norms = A.cwiseAbs().colwise().sum().maxCoeff() * A_inverse.cwiseAbs().colwise().sum().maxCoeff();
  return norms > 0.0 && std::isfinite(norms) ? 1.0 / norms : 0.0;
}

}  // namespace mobman
