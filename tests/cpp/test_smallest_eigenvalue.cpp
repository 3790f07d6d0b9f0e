// The warm-started smallest eigenvalue (math/smallest_eigenvalue.hpp) against Eigen's eigensolver:
// within its stated bound along smooth paths of J J^T, through a crossing of the two smallest
// eigenvalues, at a singular matrix and from a cold start; the warm path actually taken; no allocation.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <cmath>
#include <random>

#include "alloc_counter.hpp"
#include "mobman/math/smallest_eigenvalue.hpp"

namespace mobman {
namespace {

using Matrix = SmallestEigenvalue::Matrix;

double exact(const Matrix& A) { return Eigen::SelfAdjointEigenSolver<Matrix>(A).eigenvalues()(0); }

// The bound the header states.
double bound(const Matrix& A) { return 1e-9 * std::abs(exact(A)) + 1e-13 * A.trace(); }

// J(s) J(s)^T for a 6 x 9 J(s) = J0 + s J1: a smooth path of PSD matrices.
Matrix along(const Eigen::Matrix<double, 6, 9>& J0, const Eigen::Matrix<double, 6, 9>& J1, double s) {
  const Eigen::Matrix<double, 6, 9> J = J0 + s * J1;
  return J * J.transpose();
}

TEST(SmallestEigenvalue, WithinItsBoundAlongSmoothPathsAndWarmStarted) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  int warm = 0, calls = 0;
  for (int path = 0; path < 50; ++path) {
    Eigen::Matrix<double, 6, 9> J0, J1;
    for (int i = 0; i < J0.size(); ++i) J0(i) = n(rng), J1(i) = n(rng);
    SmallestEigenvalue smallest;
    for (int k = 0; k < 200; ++k) {
      const Matrix A = along(J0, J1, 1e-3 * k);
      EXPECT_NEAR(smallest(A), exact(A), bound(A)) << "path " << path << " step " << k;
      if (k == 0) EXPECT_EQ(smallest.iterations(), -1);  // the first call has no vector to start from
      warm += smallest.iterations() >= 0;
      ++calls;
    }
  }
  EXPECT_GT(warm, 0.8 * calls);  // measured 0.88: the eigensolver only where the warm start fails
}

TEST(SmallestEigenvalue, FollowsACrossingOfTheTwoSmallest) {
  // diag(1 + s, 2 - s, 3, 4, 5, 6) rotated: the smallest eigenvector changes at s = 0.5.
  Eigen::Matrix<double, 6, 6> Q = Eigen::Matrix<double, 6, 6>::Random().householderQr().householderQ();
  SmallestEigenvalue smallest;
  for (int k = 0; k <= 100; ++k) {
    const double s = 0.01 * k;
    Eigen::Matrix<double, 6, 1> d;
    d << 1 + s, 2 - s, 3, 4, 5, 6;
    const Matrix A = Q * d.asDiagonal() * Q.transpose();
    EXPECT_NEAR(smallest(A), std::min(1 + s, 2 - s), bound(A)) << s;
  }
}

TEST(SmallestEigenvalue, SingularAndZeroMatrices) {
  std::mt19937 rng(8);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix<double, 6, 5> B;
  for (int i = 0; i < B.size(); ++i) B(i) = n(rng);
  const Matrix A = B * B.transpose();  // rank 5
  SmallestEigenvalue smallest;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(smallest(A), 0.0, 1e-12 * A.trace());
  EXPECT_EQ(smallest(Matrix::Zero()), 0.0);
  EXPECT_NEAR(smallest(Matrix::Identity()), 1.0, 1e-12);
}

TEST(SmallestEigenvalue, DoesNotAllocate) {
  Eigen::Matrix<double, 6, 9> J0 = Eigen::Matrix<double, 6, 9>::Random(), J1 = Eigen::Matrix<double, 6, 9>::Random();
  SmallestEigenvalue smallest;
  double sink = 0;
  EXPECT_EQ(test::allocations_during([&] {
              for (int k = 0; k < 50; ++k) sink += smallest(along(J0, J1, 1e-3 * k));
            }),
            0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace mobman
