// The fixed-size L D L^T (math/ldlt.hpp) against Eigen's: positive definite
// and indefinite systems, one and many right-hand sides, its pivots against
// Sylvester's criterion, refusal of a zero or non-finite pivot; no allocation.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <random>

#include "alloc_counter.hpp"
#include "mobman/math/ldlt.hpp"

namespace mobman {
namespace {

using Matrix = Ldlt<6>::Matrix;
using Vector = Ldlt<6>::Vector;

Matrix random_spd(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix<double, 6, 9> J;
  for (int i = 0; i < J.size(); ++i) J(i) = n(rng);
  return J * J.transpose();
}

// Q diag(eigenvalues) Q^T with Q random orthogonal.
Matrix with_eigenvalues(std::mt19937& rng, const Vector& eigenvalues) {
  std::normal_distribution<double> n(0.0, 1.0);
  Matrix R;
  for (int i = 0; i < R.size(); ++i) R(i) = n(rng);
  const Matrix Q = R.householderQr().householderQ();
  return Q * eigenvalues.asDiagonal() * Q.transpose();
}

TEST(Ldlt, SolvesPositiveDefiniteSystemsAsEigensLlt) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Matrix A = random_spd(rng);
    const Ldlt<6> ldlt(A);
    ASSERT_TRUE(ldlt.ok());
    const Eigen::LLT<Matrix> llt(A);
    EXPECT_GT(ldlt.pivots().minCoeff(), 0.0);
    EXPECT_NEAR(ldlt.determinant(), A.determinant(), 1e-10 * std::abs(A.determinant()));
    // The pivots are the squares of the Cholesky factor's diagonal.
    EXPECT_LT((ldlt.pivots() - llt.matrixLLT().diagonal().cwiseAbs2()).norm(), 1e-12 * A.trace());
    Vector b;
    for (int i = 0; i < 6; ++i) b(i) = n(rng);
    EXPECT_LT((A * ldlt.solve(b) - b).norm(), 1e-10 * b.norm() * A.norm());
    // Many right-hand sides: columns of run-time number, and of compile-time number.
    Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 9> X(6, 7);
    for (int i = 0; i < X.size(); ++i) X(i) = n(rng);
    const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 9> B = X;
    ldlt.solve_in_place(X);
    EXPECT_LT((X - llt.solve(B)).norm(), 1e-10 * B.norm() * A.norm());
    Eigen::Matrix<double, 6, 2> Y = B.leftCols<2>();
    ldlt.solve_in_place(Y);
    EXPECT_LT((Y - X.leftCols<2>()).norm(), 1e-12 * X.leftCols<2>().norm());
  }
}

TEST(Ldlt, IndefiniteSystemsAndTheirInertia) {
  std::mt19937 rng(12);
  Vector eigenvalues;
  eigenvalues << -0.3, 0.5, 1.0, 2.0, -4.0, 8.0;
  for (int trial = 0; trial < 100; ++trial) {
    const Matrix A = with_eigenvalues(rng, eigenvalues);
    const Ldlt<6> ldlt(A);
    ASSERT_TRUE(ldlt.ok());
    // Sylvester's law of inertia: as many negative pivots as negative eigenvalues.
    EXPECT_EQ((ldlt.pivots().array() < 0.0).count(), 2);
    const Vector b = Vector::Ones();
    EXPECT_LT((A * ldlt.solve(b) - b).norm(), 1e-9);
  }
}

TEST(Ldlt, RefusesAZeroOrNonFinitePivot) {
  Matrix A = Matrix::Identity();
  A(0, 0) = 0.0;  // the first pivot
  EXPECT_FALSE(Ldlt<6>(A).ok());
  Matrix B = Matrix::Identity();
  B(3, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(Ldlt<6>(B).ok());
  Matrix C = Matrix::Identity();
  C(5, 5) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(Ldlt<6>(C).ok());
  // [[1, 1], [1, 1]] in the leading block: the second pivot is 1 - 1 = 0.
  Matrix D = Matrix::Identity();
  D(0, 1) = D(1, 0) = D(1, 1) = 1.0;
  EXPECT_FALSE(Ldlt<6>(D).ok());
  Ldlt<6> ldlt(Matrix::Identity());
  EXPECT_TRUE(ldlt.ok());
  EXPECT_FALSE(ldlt.compute(D));  // a failed refactorisation says so
  EXPECT_FALSE(ldlt.ok());
}

TEST(Ldlt, OtherSizes) {
  Eigen::Matrix3d A;
  A << 4, 1, 2, 1, 3, 0, 2, 0, 5;
  const Ldlt<3> ldlt(A);
  ASSERT_TRUE(ldlt.ok());
  const Eigen::Vector3d b(1, 2, 3);
  EXPECT_LT((A * ldlt.solve(b) - b).norm(), 1e-14);
  EXPECT_NEAR(ldlt.determinant(), A.determinant(), 1e-12);
}

TEST(Ldlt, DoesNotAllocate) {
  std::mt19937 rng(13);
  const Matrix A = random_spd(rng);
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 9> X = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 9>::Ones(6, 7);
  double sink = 0;
  EXPECT_EQ(test::allocations_during([&] {
              Ldlt<6> ldlt(A);
              ldlt.solve_in_place(X);
              sink += ldlt.solve(Vector::Ones()).sum() + ldlt.determinant();
            }),
            0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace mobman
