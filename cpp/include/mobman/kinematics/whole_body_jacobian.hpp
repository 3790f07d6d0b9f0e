#pragma once
// Velocity kinematics of the mobile manipulator (seed 3.134-3.138): the
// end-effector twist in the world, xi' = J_n(q) eta, rows (v_x, v_y, v_z) of
// the end-effector origin [m/s] and (w_x, w_y, w_z) [rad/s], all in world
// coordinates. J_n = J(q) blkdiag(S(beta), I): J is the holonomic Jacobian
// over q' = [x', y', beta', qd_a] and S the skid-steer velocity map (3.91),
// which allows the lateral body velocity -x_ICR omega and reduces to the
// seed's G(q_b) (3.135) at x_ICR = 0. Frames: model/mobile_manipulator.hpp.
// Hot path: no allocation, noexcept; q has configuration_size() entries and
// eta input_size() (checked at the Python boundary, asserted in debug).
#include "mobman/model/mobile_manipulator.hpp"

namespace mobman {

// J (6 x (3 + dof)), columns [x, y, beta, q_a].
void holonomic_jacobian(const MobileManipulator& model, const VectorRef& q, HolonomicJacobian& J) noexcept;

// J_n (6 x (2 + dof)) of (3.138), columns [v, omega, q_a].
void whole_body_jacobian(const MobileManipulator& model, const VectorRef& q, WholeBodyJacobian& Jn) noexcept;

// J_n and the end-effector pose (whole_body_forward_kinematics) from one pass
// of the chain, for a caller that needs both (a controller, each period):
// about the cost of J_n alone, instead of J_n plus FK.
void whole_body_jacobian(const MobileManipulator& model, const VectorRef& q, WholeBodyJacobian& Jn,
                         Pose& end_effector) noexcept;

// J_n'(q, eta) eta: the end-effector's acceleration [a; alpha] (world, its
// origin) at eta' = 0, so that [a; alpha] = J_n eta' + J_n' eta.
Vector6d whole_body_jacobian_derivative_times_velocity(const MobileManipulator& model, const VectorRef& q,
                                                       const VectorRef& eta) noexcept;

// q' = blkdiag(S(beta), I) eta: [x', y', beta', qd_a].
void configuration_rate(const MobileManipulator& model, const VectorRef& q, const VectorRef& eta,
                        WholeBodyConfiguration& q_dot) noexcept;

}  // namespace mobman
