#pragma once
// Yoshikawa's manipulability of an arm (Yoshikawa, IJRR 4(2), 1985): the
// product of the singular values of its geometric Jacobian at the tip,
// w = sqrt(det(J J^T)) for dof >= 6 (sqrt(det(J^T J)) below), independent of
// the coordinates the rows are expressed in. Hot path: no allocation,
// noexcept; q has model.dof() entries.
#include "mobman/model/arm_model.hpp"

namespace mobman {

double manipulability(const ArmModel& model, const VectorRef& q) noexcept;

// w and its gradient dw/dq (dof entries), from the singular value
// decomposition J = U Sigma V^T: dw/dq_i = sum_k (prod_{l != k} sigma_l)
// u_k^T (dJ/dq_i) v_k, with dJ/dq_i analytic (column j of J is
// [z_j x (p - o_j); z_j]: for i <= j, dJ_j/dq_i = [z_i x J_j,lin; z_i x z_j],
// for i > j, [z_j x J_i,lin; 0]). Defined everywhere the singular values are
// distinct (exact for a repeated one only when it is the zero one alone).
// For dof >= 6 with J J^T well conditioned the same gradient comes from its
// factor J J^T = L D L^T (math/ldlt.hpp), w = sqrt(prod d_i),
// dw/dq_i = w <(J J^T)^-1 J, dJ/dq_i>_F (five times cheaper).
double manipulability_gradient(const ArmModel& model, const VectorRef& q, VectorJ& gradient) noexcept;

// The same from the arm's geometric Jacobian at its tip (6 x dof, rows
// linear then angular, in any one frame: its angular rows are the joint axes
// z_i), for a caller that has it already (the whole-body resolvers: the arm's
// columns of J_n, in the world frame).
double manipulability_gradient(const Jacobian& J, VectorJ& gradient) noexcept;

}  // namespace mobman
