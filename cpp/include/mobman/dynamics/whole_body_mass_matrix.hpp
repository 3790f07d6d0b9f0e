#pragma once
// Mass matrix M(q_a) of the mobile manipulator over nu = [v_x, v_y, omega,
// qd_a] (dynamics/whole_body_rnea.hpp): the arm's fixed-base M (the composite
// rigid body algorithm, dynamics/mass_matrix.hpp) in the joint block, and the
// base rows from the composite inertias of the arm's subtrees moved into B
// (Featherstone 6.2 with the planar root as joint 0): column j of the
// coupling is S_b^T X* (I_j^c S_j), the base block S_b^T (I_base + I_arm) S_b.
// Full symmetric (3 + dof) x (3 + dof). Hot path: no allocation, noexcept;
// q has 3 + dof entries (only q_a is read).
#include "mobman/model/mobile_manipulator.hpp"

namespace mobman {

void whole_body_mass_matrix(const MobileManipulator& model, const VectorRef& q, WholeBodyMassMatrix& M) noexcept;

}  // namespace mobman
