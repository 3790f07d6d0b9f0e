#include "mobman/kinematics/null_space.hpp"

#include <Eigen/SVD>

namespace mobman {

int null_space_basis(const WholeBodyJacobian& Jn, WholeBodyMatrix& basis) noexcept {
  // Fixed capacities: the decomposition allocates nothing.
  Eigen::JacobiSVD<WholeBodyJacobian> svd(Jn, Eigen::ComputeFullV);
  const int n = static_cast<int>(Jn.cols());
  const int rank = static_cast<int>(svd.rank());
  basis = svd.matrixV().rightCols(n - rank);
  return rank;
}

}  // namespace mobman
