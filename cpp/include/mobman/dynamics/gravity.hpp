#pragma once
// Generalised gravity g(q) = dP/dq (seed 3.49): the torques that hold the arm
// at rest under the gravitational acceleration `gravity` (base frame).
// O(n): tau_i = z_i . ((c_sub,i - p_i) x (-m_sub,i g)) with the mass and CoM of
// the subchain moved by joint i. Hot path: no allocation, noexcept.
#include "mobman/dynamics/rnea.hpp"

namespace mobman {

void gravity(const ArmModel& model, const VectorRef& q, VectorJ& g,
             const Eigen::Vector3d& gravity = kStandardGravity) noexcept;

}  // namespace mobman
