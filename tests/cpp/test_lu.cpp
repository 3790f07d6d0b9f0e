// The fixed-size partial-pivoting LU (math/lu.hpp) against Eigen's: solves,
// the inverse and the exact reciprocal condition number; refusal of a
// singular or non-finite matrix; no allocation.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>

#include "alloc_counter.hpp"
#include "mobman/math/lu.hpp"

namespace mobman {
namespace {

using Matrix = PartialPivLu<6>::Matrix;

double norm1(const Matrix& M) { return M.cwiseAbs().colwise().sum().maxCoeff(); }

Matrix random_matrix(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Matrix A;
  for (int i = 0; i < A.size(); ++i) A(i) = n(rng);
  return A;
}

TEST(PartialPivLu, SolvesAndInvertsAsEigensLu) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 200; ++trial) {
    Matrix A = random_matrix(rng);
    if (trial % 4 == 0) A.row(trial % 6) *= 1e-6;  // badly scaled: pivoting matters
    const PartialPivLu<6> lu(A);
    ASSERT_TRUE(lu.ok());
    const Eigen::PartialPivLU<Matrix> reference(A);
    const Matrix inverse = lu.inverse(), expected = reference.inverse();
    EXPECT_LT((inverse - expected).norm(), 1e-9 * expected.norm()) << trial;
    Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 9> X = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 9>::Random(6, 3);
    const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 9> B = X;
    lu.solve_in_place(X);
    EXPECT_LT((A * X - B).norm(), 1e-9 * B.norm() * norm1(A) * norm1(expected)) << trial;
    EXPECT_NEAR(reciprocal_condition(A, inverse), 1.0 / (norm1(A) * norm1(expected)),
                1e-9 / (norm1(A) * norm1(expected)));
    // Eigen's rcond() estimates ||A^-1||_1 from below: never under the exact value.
    EXPECT_GE(reference.rcond(), reciprocal_condition(A, inverse) * (1.0 - 1e-9));
  }
}

TEST(PartialPivLu, NeedsPivoting) {
  Matrix A = Matrix::Identity();
  A.topLeftCorner<2, 2>() << 0.0, 1.0, 1.0, 0.0;  // a zero leading pivot without row exchange
  const PartialPivLu<6> lu(A);
  ASSERT_TRUE(lu.ok());
  EXPECT_LT((lu.inverse() - A).norm(), 1e-15);  // a permutation is its own inverse here
}

TEST(PartialPivLu, RefusesSingularAndNonFiniteMatrices) {
  Matrix A = Matrix::Identity();
  A.col(4) = A.col(2);
  EXPECT_FALSE(PartialPivLu<6>(A).ok());
  Matrix B = Matrix::Identity();
  B(2, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(PartialPivLu<6>(B).ok());
  EXPECT_FALSE(PartialPivLu<6>(Matrix::Zero()).ok());
  EXPECT_EQ(reciprocal_condition(Matrix::Zero(), Matrix::Zero()), 0.0);
}

TEST(PartialPivLu, DoesNotAllocate) {
  std::mt19937 rng(32);
  const Matrix A = random_matrix(rng);
  double sink = 0;
  EXPECT_EQ(test::allocations_during([&] {
              const PartialPivLu<6> lu(A);
              sink += reciprocal_condition(A, lu.inverse());
            }),
            0u);
  EXPECT_GT(sink, 0.0);
}

}  // namespace
}  // namespace mobman
