#pragma once
// Dense Cholesky of a small symmetric positive definite matrix, in place:
// cholesky_factor overwrites the lower triangle of A (read) with L, A = L L^T,
// and returns false if A is not positive definite; cholesky_substitute then
// overwrites b with A^-1 b, and cholesky_substitute_rows overwrites the n
// rows of X (up to 3 n columns) with A^-1 X: the substitutions' row updates run
// over all right-hand sides at once (X row-major, so a row is contiguous).
// Used by forward dynamics and the linearisation (dynamics/), header-only so
// that the 7-joint loops inline into their callers. noexcept, no allocation.
#include <cmath>

#include "mobman/fwd.hpp"

namespace mobman {

using RightHandSides = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMaxDof, 3 * kMaxDof>;

namespace detail {

// The Cholesky factorisation and substitution for n = N at compile time (N >
// 0: the loops unroll) or n = A's size (N = 0). Written so that the
// dependency chains are short (measured: the dot-product forms spent most of
// their time waiting on one accumulator): the factorisation is right-looking
// (column j done, it updates the trailing lower triangle, independent
// updates), the substitutions update all later entries once one is known,
// and divisions are reciprocals taken once per column.
template <int N>
bool cholesky_factor_n(MatrixJ& A) noexcept {
  const int n = N > 0 ? N : static_cast<int>(A.rows());
  for (int j = 0; j < n; ++j) {
    const double d = A(j, j);
    if (!(d > 0.0)) return false;
    const double l = std::sqrt(d), r = 1.0 / l;
    A(j, j) = l;
    for (int i = j + 1; i < n; ++i) A(i, j) *= r;
    for (int k = j + 1; k < n; ++k)
      for (int i = k; i < n; ++i) A(i, k) -= A(i, j) * A(k, j);
  }
  return true;
}

template <int N>
void cholesky_substitute_n(const MatrixJ& A, VectorJ& b) noexcept {
  const int n = N > 0 ? N : static_cast<int>(A.rows());
  double r[kMaxDof];
  for (int i = 0; i < n; ++i) r[i] = 1.0 / A(i, i);
  for (int k = 0; k < n; ++k) {  // L y = b
    b(k) *= r[k];
    for (int i = k + 1; i < n; ++i) b(i) -= A(i, k) * b(k);
  }
  for (int k = n - 1; k >= 0; --k) {  // L^T x = y
    b(k) *= r[k];
    for (int i = 0; i < k; ++i) b(i) -= A(k, i) * b(k);
  }
}

template <int N>
void cholesky_substitute_rows_n(const MatrixJ& A, RightHandSides& X) noexcept {
  const int n = N > 0 ? N : static_cast<int>(A.rows());
  for (int k = 0; k < n; ++k) {  // L Y = X
    X.row(k) *= 1.0 / A(k, k);
    for (int i = k + 1; i < n; ++i) X.row(i) -= A(i, k) * X.row(k);
  }
  for (int k = n - 1; k >= 0; --k) {  // L^T Z = Y
    X.row(k) *= 1.0 / A(k, k);
    for (int i = 0; i < k; ++i) X.row(i) -= A(k, i) * X.row(k);
  }
}

}  // namespace detail

inline bool cholesky_factor(MatrixJ& A) noexcept { return A.rows() == 7 ? detail::cholesky_factor_n<7>(A) : detail::cholesky_factor_n<0>(A); }

inline void cholesky_substitute(const MatrixJ& A, VectorJ& b) noexcept {
  A.rows() == 7 ? detail::cholesky_substitute_n<7>(A, b) : detail::cholesky_substitute_n<0>(A, b);
}

inline void cholesky_substitute_rows(const MatrixJ& A, RightHandSides& X) noexcept {
  A.rows() == 7 ? detail::cholesky_substitute_rows_n<7>(A, X) : detail::cholesky_substitute_rows_n<0>(A, X);
}

}  // namespace mobman
