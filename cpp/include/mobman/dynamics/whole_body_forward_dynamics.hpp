#pragma once
// Forward dynamics of the coupled model (dynamics/whole_body_rnea.hpp):
// nud = M(q_a)^-1 (tau - h(q_a, nu)) for generalized forces tau over nu (the
// planar forces on the base and the joint torques, friction already in them),
// by a Cholesky solve of the mass matrix (dynamics/whole_body_mass_matrix.hpp).
// Returns false (nud untouched) if M is not positive definite, which a
// validated model does not produce. noexcept, allocation-free.
#include "mobman/model/mobile_manipulator.hpp"

namespace mobman {

bool whole_body_forward_dynamics(const MobileManipulator& model, const VectorRef& q, const VectorRef& nu,
                                 const VectorRef& tau, WholeBodyVelocity& nud) noexcept;

}  // namespace mobman
