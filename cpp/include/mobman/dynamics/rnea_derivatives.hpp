#pragma once
// Analytical partial derivatives of the inverse dynamics tau = RNEA(q, qd, qdd)
// (seed 3.141-3.142): dtau/dq, dtau/dqd and dtau/dqdd = M(q), in one O(n^2)
// pass (Carpentier & Mansard, "Analytical derivatives of rigid body dynamics
// algorithms", RSS 2018; the algorithm of Pinocchio's
// computeRNEADerivatives), for a base moving as env.base under env.gravity.
// Exact (no finite differences). Hot path: no allocation, noexcept.
#include "mobman/dynamics/rnea.hpp"

namespace mobman {

void rnea_derivatives(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& qdd,
                      MatrixJ& dtau_dq, MatrixJ& dtau_dqd, MatrixJ& M, const Environment& env = Environment{}) noexcept;

}  // namespace mobman
