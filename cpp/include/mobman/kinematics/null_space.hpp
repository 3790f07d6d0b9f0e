#pragma once
// The null space of the nonholonomic Jacobian J_n (seed 3.139): the input
// rates eta that leave the end-effector still, J_n eta = 0 -- the
// self-motions the redundancy resolvers (control/whole_body/) spend on
// secondary objectives. Hot path: no allocation, noexcept.
#include "mobman/fwd.hpp"

namespace mobman {

// An orthonormal basis of ker J_n (its columns, from the singular value
// decomposition J_n = U S V^T: the columns of V past the rank), and the rank.
// Singular values below max(6, cols) eps sigma_max count as zero (Eigen's
// default threshold), so a singular J_n has more than cols - 6 columns.
int null_space_basis(const WholeBodyJacobian& Jn, WholeBodyMatrix& basis) noexcept;

}  // namespace mobman
