#include "mobman/kinematics/manipulability.hpp"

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

}  // namespace

double manipulability(const ArmModel& model, const VectorRef& q) noexcept {
  Jacobian J;
  jacobian(model, q, J, JacobianFrame::kBase);
  const Svd svd(J);  // singular values only
  return product(svd, std::min(6, model.dof()));
}

double manipulability_gradient(const ArmModel& model, const VectorRef& q, VectorJ& gradient) noexcept {
  const int n = model.dof(), rank = std::min(6, n);
  FrameArray frames;
  joint_frames(model, q, frames);
  Jacobian J;
  jacobian_from_frames(n, frames, J, JacobianFrame::kBase);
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
    const Eigen::Vector3d Ji_lin = J.col(i).head<3>();
    // dJ/dq_i, column by column, contracted with u_k, v_k on the fly.
    for (int j = 0; j < n; ++j) {
      Eigen::Matrix<double, 6, 1> dJ;
      const Eigen::Vector3d z_j = J.col(j).tail<3>();
      if (i <= j) {
        dJ << z_i.cross(J.col(j).head<3>()), z_i.cross(z_j);
      } else {
        dJ << z_j.cross(Ji_lin), Eigen::Vector3d::Zero();
      }
      for (int k = 0; k < rank; ++k) gradient(i) += c(k) * U.col(k).dot(dJ) * V(j, k);
    }
  }
  return product(svd, rank);
}

}  // namespace mobman
