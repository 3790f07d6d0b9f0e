#pragma once
// A = L D L^T of a fixed-size symmetric matrix, without pivoting: L unit lower
// triangular, D diagonal. For a positive definite A it is the Cholesky
// factorisation without its square roots (every pivot d_i > 0, det A = prod d_i);
// for an indefinite A it exists while no pivot vanishes, which is what inverse
// iteration needs from A - rho I (math/smallest_eigenvalue.hpp).
//
// Why not Eigen's LLT/LDLT for the 6 x 6 systems of the whole-body resolvers:
// their triangular solves are out-of-line kernels of run-time size: a 6 x 6
// factorisation and a 6 x 7 solve took 0.50 us here, against 0.16 us for these
// unrolled loops, and with one right-hand side 0.21 against 0.05 us
// (bench/RESULTS.md, "Whole-body redundancy resolution").
// The pivots' reciprocals are taken once, at factorisation, so that solves
// multiply only. Like math/cholesky.hpp, the factorisation is right-looking:
// a column done, it updates the trailing triangle (independent updates, short
// dependency chains). Header-only so that the loops unroll into the caller;
// noexcept, no allocation.
#include <Eigen/Core>
#include <cmath>

#include "mobman/math/unroll.hpp"

namespace mobman {

template <int N>
class Ldlt {
 public:
  using Matrix = Eigen::Matrix<double, N, N>;
  using Vector = Eigen::Matrix<double, N, 1>;

  Ldlt() = default;
  explicit Ldlt(const Matrix& A) noexcept { compute(A); }

  // Factors A from its lower triangle. False (and solve() must not be used)
  // when a pivot is zero or not finite.
  bool compute(const Matrix& A) noexcept {
    factor_ = A;
    ok_ = false;
    MOBMAN_UNROLL
    for (int j = 0; j < N; ++j) {
      const double d = factor_(j, j);
      if (!(std::isfinite(d) && d != 0.0)) return false;
      const double r = 1.0 / d;
      inverse_pivots_(j) = r;
      // The trailing update from the unscaled column, then the column's scaling: 30 % faster than the
      // other order (measured), as the update's chain does not wait for the scaled column.
      MOBMAN_UNROLL
      for (int k = j + 1; k < N; ++k) {
        const double l_kj = factor_(k, j) * r;
        MOBMAN_UNROLL
        for (int i = k; i < N; ++i) factor_(i, k) -= factor_(i, j) * l_kj;
      }
      MOBMAN_UNROLL
      for (int i = j + 1; i < N; ++i) factor_(i, j) *= r;
    }
    ok_ = true;
    return true;
  }

  bool ok() const noexcept { return ok_; }
  // d_i: all > 0 exactly when A is positive definite (Sylvester), given ok().
  Vector pivots() const noexcept { return factor_.diagonal(); }
  double determinant() const noexcept { return factor_.diagonal().prod(); }

  // X <- A^-1 X (X has N rows). With columns fixed at compile time, row by
  // row (the columns' updates independent, interleaved); else column by
  // column, each unrolled.
  template <class Rhs>
  void solve_in_place(Eigen::MatrixBase<Rhs>& X) const noexcept {
    if constexpr (Rhs::ColsAtCompileTime == Eigen::Dynamic) {
      for (Eigen::Index c = 0; c < X.cols(); ++c) {
        Vector x = X.col(c);
        substitute(x);
        X.col(c) = x;
      }
    } else {
      substitute(X);
    }
  }
  Vector solve(const Vector& b) const noexcept {
    Vector x = b;
    substitute(x);
    return x;
  }

 private:
  template <class Rhs>
  void substitute(Eigen::MatrixBase<Rhs>& X) const noexcept {
    MOBMAN_UNROLL
    for (int k = 0; k < N; ++k)  // L Y = X
      MOBMAN_UNROLL
      for (int i = k + 1; i < N; ++i) X.row(i) -= factor_(i, k) * X.row(k);
    MOBMAN_UNROLL
    for (int i = 0; i < N; ++i) X.row(i) *= inverse_pivots_(i);  // D Z = Y
    MOBMAN_UNROLL
    for (int k = N - 1; k > 0; --k)  // L^T X = Z
      MOBMAN_UNROLL
      for (int i = 0; i < k; ++i) X.row(i) -= factor_(k, i) * X.row(k);
  }

  Matrix factor_ = Matrix::Zero();  // strictly lower: L; diagonal: D
  Vector inverse_pivots_ = Vector::Zero();
  bool ok_ = false;
};

}  // namespace mobman
