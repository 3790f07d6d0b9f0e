#pragma once
// Joint friction torques F(qd) of the seed's model (3.57), one per joint
// (3.58's "sum" is the vector of the per-joint terms): with the parameters
// of ArmModel's JointFriction,
//   F_k = b_v qd_k + s(qd_k) [b_d + (b_s - b_d) exp(-|qd_k| / eps)],
// s = sgn (kExact: the seed's model, discontinuous at qd_k = 0 where F_k = 0)
// or s = tanh(qd_k / delta) (kSmooth: for numerical integration). eps = 0
// means no Stribeck term. Hot path: no allocation, noexcept.
#include "mobman/dynamics/rnea.hpp"

namespace mobman {

enum class FrictionModel { kExact, kSmooth };

void friction(const ArmModel& model, const VectorRef& qd, VectorJ& F,
              FrictionModel kind = FrictionModel::kExact) noexcept;

// dF/dqd (diagonal): the smooth model's derivative; for kExact the derivative
// away from qd_k = 0 (at qd_k = 0 only the viscous term).
void friction_derivative(const ArmModel& model, const VectorRef& qd, VectorJ& dF,
                         FrictionModel kind = FrictionModel::kSmooth) noexcept;

// The three basis functions of joint k's friction, in which F_k is linear:
// F_k = b_v * phi[0] + b_d * phi[1] + b_s * phi[2] (the regressor's columns).
Eigen::Vector3d friction_basis(const JointFriction& p, double qd, FrictionModel kind) noexcept;

}  // namespace mobman
