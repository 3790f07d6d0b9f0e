#pragma once
// The coupled dynamics under the skid-steer constraint (3.87), v_y =
// -x_ICR omega (x_ICR the base's nominal constant BaseParams::x_icr): the
// reduced model of the controllers, in eta = [v, omega, qd_a] (2 + dof),
//   Mbar eta_d + Cbar eta + Rbar = Bbar tau,   tau = [tau_L, tau_R, tau_a],
// extending (3.117)-(3.125) to a base that carries a moving arm. With nu =
// S eta (S: v_x = v, v_y = -x_ICR omega, omega, qd_a; constant) and the
// full model M nud + h = [traction - ground resistance; tau_a - F_a]
// (dynamics/whole_body_rnea.hpp), projected with S^T as (3.119) does:
//   Mbar = S^T M S                          (3.123 with the arm's inertia)
//   Cbar eta = S^T (h(q, S eta) - g(q_a))   (3.122: Coriolis and centrifugal)
//   Rbar = S^T [ground resistance (3.105)-(3.108) with the wheels' loads of
//          dynamics/wheel_loads.hpp; g(q_a) + F_a(qd_a)]   (3.124)
//   Bbar = blkdiag((1/r) [1, 1; -c, c], 1)   (3.125)
// The loads, hence Rbar, depend on the acceleration: they are evaluated at
// eta_d (zero: the loads of steady motion). noexcept, allocation-free.
#include "mobman/dynamics/friction.hpp"
#include "mobman/dynamics/wheel_loads.hpp"
#include "mobman/model/mobile_manipulator.hpp"

namespace mobman {

struct WholeBodyReducedDynamics {
  WholeBodyMatrix M;     // Mbar (2 + dof) x (2 + dof)
  WholeBodyInputs C_eta; // Cbar eta (2 + dof)
  WholeBodyInputs R;     // Rbar (2 + dof)
  WholeBodyMatrix B;     // Bbar (2 + dof) x (2 + dof), over [tau_L, tau_R, tau_a]
  WheelLoads loads;      // at (eta, eta_d)
};

void whole_body_reduced_dynamics(const MobileManipulator& model, const VectorRef& q, const VectorRef& eta,
                                 const VectorRef& eta_dot, WholeBodyReducedDynamics& out,
                                 FrictionModel joint_friction = FrictionModel::kSmooth) noexcept;

// nu = S eta: the full model's velocity of a base that obeys (3.87).
void constrained_velocity(const MobileManipulator& model, const VectorRef& eta, WholeBodyVelocity& nu) noexcept;

}  // namespace mobman
