// gram_matrix (math/gram_matrix.hpp): J W J^T against Eigen's product, for
// run-time and compile-time column counts, with and without weights.
#include <gtest/gtest.h>

#include <random>

#include "alloc_counter.hpp"
#include "mobman/math/gram_matrix.hpp"

namespace mobman {
namespace {

TEST(GramMatrix, EqualsTheProduct) {
  std::mt19937 rng(21);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int cols : {0, 1, 6, 7, 9}) {
    Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 9> J(6, cols);
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 9, 1> w(cols);
    for (int i = 0; i < J.size(); ++i) J(i) = n(rng);
    for (int i = 0; i < cols; ++i) w(i) = std::abs(n(rng));
    const Eigen::Matrix<double, 6, 6> A = J * J.transpose(), B = J * w.asDiagonal() * J.transpose();
    EXPECT_LT((gram_matrix(J) - A).norm(), 1e-13 * (1.0 + A.norm())) << cols;
    EXPECT_LT((gram_matrix(J, w) - B).norm(), 1e-13 * (1.0 + B.norm())) << cols;
  }
  const Eigen::Matrix<double, 6, 4> F = Eigen::Matrix<double, 6, 4>::Random();
  EXPECT_LT((gram_matrix(F) - F * F.transpose()).norm(), 1e-14);
}

TEST(GramMatrix, DoesNotAllocate) {
  const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 9> J = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 9>::Ones(6, 9);
  double sink = 0;
  EXPECT_EQ(test::allocations_during([&] { sink += gram_matrix(J).sum() + gram_matrix(J, J.row(0)).sum(); }), 0u);
  EXPECT_EQ(sink, 2 * 36 * 9);  // every entry of J J^T is 9
}

}  // namespace
}  // namespace mobman
