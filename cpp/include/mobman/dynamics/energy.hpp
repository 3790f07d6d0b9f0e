#pragma once
// Kinetic and potential energy of the arm's links (seed 3.35, 3.38).
// Kinetic: 1/2 qd^T M(q) qd on a fixed base; with env.base moving, the links'
// kinetic energy in the inertial frame momentarily aligned with the base.
// Potential: P = -sum_i m_i g^T c_i (c_i the CoM of link i in the base frame;
// zero at the base origin), so that g(q) = dP/dq. Hot path: noexcept.
#include "mobman/dynamics/rnea.hpp"

namespace mobman {

double kinetic_energy(const ArmModel& model, const VectorRef& q, const VectorRef& qd,
                      const BaseMotion& base = BaseMotion{}) noexcept;
double potential_energy(const ArmModel& model, const VectorRef& q,
                        const Eigen::Vector3d& gravity = kStandardGravity) noexcept;

}  // namespace mobman
