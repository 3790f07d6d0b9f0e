#include "mobman/kinematics/manipulability.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>

#include "mobman/kinematics/jacobian.hpp"

namespace mobman {
namespace {

using Svd = Eigen::JacobiSVD<Jacobian>;

// The product of the first `rank` singular values.
double product(const Svd& svd, int rank) noexcept {
  double w = 1.0;
  for (int k = 0; k < rank; ++k) w *= svd.singularValues()(k);
  return w;
}

// dJ/dq_i, column j: [z_i x J_j,lin; z_i x z_j] for i <= j, [z_j x J_i,lin; 0] for i > j.
Eigen::Matrix<double, 6, 1> jacobian_column_derivative(const Jacobian& J, const Eigen::Vector3d& z_i, int i,
                                                       int j) noexcept {
  Eigen::Matrix<double, 6, 1> dJ;
  const Eigen::Vector3d z_j = J.col(j).tail<3>();
  if (i <= j) {
    dJ << z_i.cross(J.col(j).head<3>()), z_i.cross(z_j);
  } else {
    dJ << z_j.cross(J.col(i).head<3>()), Eigen::Vector3d::Zero();
  }
  return dJ;
}

// For dof >= 6 away from singularities: w = sqrt(det(J J^T)) = prod diag(L) of
// the Cholesky factor J J^T = L L^T, and dw/dq_i = w <(J J^T)^-1 J, dJ/dq_i>_F
// (the derivative of log det). Five times cheaper than the SVD; false where
// J J^T is not numerically positive definite (the SVD handles that).
// The Cholesky factor of J J^T when it is well conditioned (dof >= 6).
bool well_conditioned_factor(const Jacobian& J, Eigen::LLT<Matrix6d>& llt) noexcept {
  if (J.cols() < 6) return false;
  llt.compute(Matrix6d(J * J.transpose()));
  const auto d = llt.matrixLLT().diagonal();
  return llt.info() == Eigen::Success && d.minCoeff() > 1e-6 * d.maxCoeff();
}

bool gradient_by_cholesky(int n, const FrameArray& frames, const Jacobian& J, VectorJ& gradient,
                          double& w) noexcept {
  Eigen::LLT<Matrix6d> llt;
  if (!well_conditioned_factor(J, llt)) return false;
  w = llt.matrixLLT().diagonal().prod();
  const Jacobian M = llt.solve(J);
  gradient.setZero(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d z_i = frames[static_cast<size_t>(i)].R.col(2);
    for (int j = 0; j < n; ++j) gradient(i) += M.col(j).dot(jacobian_column_derivative(J, z_i, i, j));
  }
  gradient *= w;
  return true;
}

}  // namespace

double manipulability(const ArmModel& model, const VectorRef& q) noexcept {
  Jacobian J;
  jacobian(model, q, J, JacobianFrame::kBase);
  Eigen::LLT<Matrix6d> llt;
  if (well_conditioned_factor(J, llt)) return llt.matrixLLT().diagonal().prod();
  const Svd svd(J);  // singular values only
  return product(svd, std::min(6, model.dof()));
}

double manipulability_gradient(const ArmModel& model, const VectorRef& q, VectorJ& gradient) noexcept {
  const int n = model.dof(), rank = std::min(6, n);
  FrameArray frames;
  joint_frames(model, q, frames);
  Jacobian J;
  jacobian_from_frames(n, frames, J, JacobianFrame::kBase);
  double w = 0.0;
  if (gradient_by_cholesky(n, frames, J, gradient, w)) return w;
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
    const Eigen::Vector3d z_i = frames[static_cast<size_t>(i)].R.col(2);
    // dJ/dq_i, column by column, contracted with u_k, v_k on the fly.
    for (int j = 0; j < n; ++j) {
      const Eigen::Matrix<double, 6, 1> dJ = jacobian_column_derivative(J, z_i, i, j);
      for (int k = 0; k < rank; ++k) gradient(i) += c(k) * U.col(k).dot(dJ) * V(j, k);
    }
  }
  return product(svd, rank);
}

}  // namespace mobman
