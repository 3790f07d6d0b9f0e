#pragma once
// The Gram matrix J W J^T of a 6 x n matrix J (n at run time, W = diag(w)),
// as n rank-one updates w_k J_k J_k^T of fixed size. Eigen's coefficient-wise
// product of run-time inner size takes each entry as a strided dot product
// (its blocked GEMM is slower still at this size); the column updates
// vectorise and unroll, ~3x faster here (bench/RESULTS.md, "Whole-body
// redundancy resolution"). Header-only; noexcept, no allocation.
#include <Eigen/Core>

namespace mobman {

template <class Columns>
Eigen::Matrix<double, 6, 6> gram_matrix(const Eigen::MatrixBase<Columns>& J) noexcept {
  static_assert(Columns::RowsAtCompileTime == 6, "gram_matrix: J must have 6 rows");
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  for (Eigen::Index k = 0; k < J.cols(); ++k) {
    const Eigen::Matrix<double, 6, 1> c = J.col(k);
    A.noalias() += c * c.transpose();
  }
  return A;
}

template <class Columns, class Weights>
Eigen::Matrix<double, 6, 6> gram_matrix(const Eigen::MatrixBase<Columns>& J,
                                        const Eigen::MatrixBase<Weights>& w) noexcept {
  static_assert(Columns::RowsAtCompileTime == 6, "gram_matrix: J must have 6 rows");
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  for (Eigen::Index k = 0; k < J.cols(); ++k) {
    Eigen::Matrix<double, 6, 1> c = J.col(k);
    const Eigen::Matrix<double, 6, 1> wc = c * w(k);
    A.noalias() += wc * c.transpose();
  }
  return A;
}

}  // namespace mobman
