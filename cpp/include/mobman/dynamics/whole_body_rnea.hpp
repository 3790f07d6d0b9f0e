#pragma once
// Inverse dynamics of the mobile manipulator as one rigid-body system: the
// base a planar rigid body (x, y, beta) carrying the arm through the fixed
// mount (docs/mobile-manipulator.md, "Coupled dynamics"). Generalized
// velocity nu = [v_x, v_y, omega, qd_a] (3 + dof): the velocity of B's origin
// in B's axes, the yaw rate, the joint rates (Pinocchio's JointModelPlanar
// root on the whole-robot URDF uses the same coordinates). The generalized
// forces
//   tau = M(q_a) nud + h(q_a, nu),   tau = [F_x, F_y, M_z, tau_a]
// are what the ground (wheels) must exert on the base along B's x and y and
// about its vertical axis, and the joint torques. Gravity is (0, 0, -g) of
// the base's data; nothing here depends on x, y, beta. Friction of any kind
// (wheels, joints) is not in tau: the plants add it. The RNEA of the arm with
// the base's motion (dynamics/rnea.hpp), then Newton-Euler of the base body
// with the arm's load on the mount: O(dof). Hot path: no allocation, noexcept;
// q (3 + dof), nu and nud (3 + dof) (checked at the Python boundary).
#include "mobman/dynamics/rnea.hpp"
#include "mobman/model/mobile_manipulator.hpp"

namespace mobman {

// What one inverse-dynamics pass gives besides tau.
struct WholeBodyWrenches {
  // Exerted by the arm on the base at the mount: force and moment about the
  // origin of the arm's base frame A, in A's axes [N, N m] (what a
  // force-torque sensor between them reads).
  spatial::Force mount;
  // Everything the world must exert on the base (about B's origin, in B's
  // axes) to produce the motion: its (f_x, f_y, n_z) are tau's base rows, and
  // its (f_z, n_x, n_y) what the wheels' normal loads carry (the base stays
  // flat; dynamics/wheel_loads.hpp).
  spatial::Force support;
};

void whole_body_rnea(const MobileManipulator& model, const VectorRef& q, const VectorRef& nu, const VectorRef& nud,
                     WholeBodyVelocity& tau, WholeBodyWrenches& wrenches) noexcept;

// tau only.
void whole_body_rnea(const MobileManipulator& model, const VectorRef& q, const VectorRef& nu, const VectorRef& nud,
                     WholeBodyVelocity& tau) noexcept;

// h(q_a, nu): the generalized forces at nud = 0 (Coriolis, centrifugal, gravity).
void whole_body_nonlinear_effects(const MobileManipulator& model, const VectorRef& q, const VectorRef& nu,
                                  WholeBodyVelocity& h) noexcept;

}  // namespace mobman
