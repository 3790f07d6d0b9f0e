#pragma once
// Coriolis matrix C(q, qd) of the Christoffel form (seed 3.48, 3.53):
//   C_kj = sum_i c_ijk qd_i,  c_ijk = (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k) / 2,
// the unique factorisation for which Mdot - 2C is skew-symmetric, computed in
// O(n^2) without differentiating M (the algorithm of Pinocchio's
// computeCoriolisMatrix; Echeandia & Wensing 2021 give the same matrix), for a
// fixed base. Hot path: no allocation, noexcept.
#include "mobman/dynamics/rnea.hpp"

namespace mobman {

void coriolis_matrix(const ArmModel& model, const VectorRef& q, const VectorRef& qd, MatrixJ& C) noexcept;

}  // namespace mobman
