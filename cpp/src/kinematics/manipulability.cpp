#include "mobman/kinematics/manipulability.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "mobman/kinematics/jacobian.hpp"
#include "mobman/math/gram_matrix.hpp"
#include "mobman/math/ldlt.hpp"

namespace mobman {
namespace {

using Svd = Eigen::JacobiSVD<Jacobian>;

// The product of the first `rank` singular values.
double product(const Svd& svd, int rank) noexcept {
  double w = 1.0;
  for (int k = 0; k < rank; ++k) w *= svd.singularValues()(k);
  return w;
}

// dJ/dq_i, column j: [z_i x J_j,lin; z_i x z_j] for i <= j, [z_j x J_i,lin; 0] for i > j (z: J's angular rows).
Eigen::Matrix<double, 6, 1> jacobian_column_derivative(const Jacobian& J, int i, int j) noexcept {
  Eigen::Matrix<double, 6, 1> dJ;
  const Eigen::Vector3d z_i = J.col(i).tail<3>(), z_j = J.col(j).tail<3>();
  if (i <= j) {
    dJ << z_i.cross(J.col(j).head<3>()), z_i.cross(z_j);
  } else {
    dJ << z_j.cross(J.col(i).head<3>()), Eigen::Vector3d::Zero();
  }
  return dJ;
}

// The factor of J J^T when it is well conditioned (dof >= 6): the Cholesky
// factor's diagonal sqrt(d_i) within 1e-6 of its largest.
bool well_conditioned_factor(const Jacobian& J, Ldlt<6>& ldlt) noexcept {
  if (J.cols() < 6) return false;
  const Matrix6d JJt = gram_matrix(J);
  if (!ldlt.compute(JJt)) return false;
  const Vector6d d = ldlt.pivots();
  return d.minCoeff() > 1e-12 * d.maxCoeff();
}

// For dof >= 6 away from singularities: w = sqrt(det(J J^T)) = sqrt(prod d_i) of
// the factor J J^T = L D L^T, and dw/dq_i = w <(J J^T)^-1 J, dJ/dq_i>_F
// (the derivative of log det). Five times cheaper than the SVD; false where
// J J^T is not numerically positive definite (the SVD handles that).
bool gradient_by_factor(const Jacobian& J, VectorJ& gradient, double& w) noexcept {
  const int n = static_cast<int>(J.cols());
  Ldlt<6> ldlt;
  if (!well_conditioned_factor(J, ldlt)) return false;
  w = std::sqrt(ldlt.determinant());
  Jacobian M = J;
  ldlt.solve_in_place(M);
  // sum_j <M_j, dJ_j/dq_i> with dJ/dq_i of jacobian_column_derivative, regrouped by u.(z x a) = z.(a x u):
  // the columns j >= i give z_i . sum_{j>=i} (a_j x m_j + z_j x n_j), those j < i give a_i . sum_{j<i} m_j x z_j
  // (a, z: J's linear and angular rows; m, n: M's), so two running sums instead of n^2 column derivatives.
  gradient.setZero(n);
  Eigen::Vector3d later = Eigen::Vector3d::Zero(), earlier = Eigen::Vector3d::Zero();
  for (int i = n - 1; i >= 0; --i) {
    later += J.col(i).head<3>().cross(M.col(i).head<3>()) + J.col(i).tail<3>().cross(M.col(i).tail<3>());
    gradient(i) = J.col(i).tail<3>().dot(later);
  }
  for (int i = 0; i < n; ++i) {
    gradient(i) += J.col(i).head<3>().dot(earlier);
    earlier += M.col(i).head<3>().cross(J.col(i).tail<3>());
  }
  gradient *= w;
  return true;
}

}  // namespace

double manipulability(const ArmModel& model, const VectorRef& q) noexcept {
  Jacobian J;
  jacobian(model, q, J, JacobianFrame::kBase);
  Ldlt<6> ldlt;
  if (well_conditioned_factor(J, ldlt)) return std::sqrt(ldlt.determinant());
  const Svd svd(J);  // singular values only
  return product(svd, std::min(6, model.dof()));
}

double manipulability_gradient(const ArmModel& model, const VectorRef& q, VectorJ& gradient) noexcept {
  FrameArray frames;
  joint_frames(model, q, frames);
  Jacobian J;
  jacobian_from_frames(model.dof(), frames, J, JacobianFrame::kBase);
  return manipulability_gradient(J, gradient);
}

double manipulability_gradient(const Jacobian& J, VectorJ& gradient) noexcept {
  const int n = static_cast<int>(J.cols()), rank = std::min(6, n);
  double w = 0.0;
  if (gradient_by_factor(J, gradient, w)) return w;
  const Svd svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // c_k = prod_{l != k} sigma_l, without dividing by a sigma that may be 0.
  Eigen::Matrix<double, 6, 1> c;
  for (int k = 0; k < rank; ++k) {
    c(k) = 1.0;
    for (int l = 0; l < rank; ++l)
      if (l != k) c(k) *= svd.singularValues()(l);
  }
  const auto& U = svd.matrixU();
  const auto& V = svd.matrixV();
  gradient.setZero(n);
  for (int i = 0; i < n; ++i) {
    // dJ/dq_i, column by column, contracted with u_k, v_k on the fly.
    for (int j = 0; j < n; ++j) {
      const Eigen::Matrix<double, 6, 1> dJ = jacobian_column_derivative(J, i, j);
      for (int k = 0; k < rank; ++k) gradient(i) += c(k) * U.col(k).dot(dJ) * V(j, k);
    }
  }
  return product(svd, rank);
}

}  // namespace mobman
