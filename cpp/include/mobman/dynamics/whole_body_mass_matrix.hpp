#pragma once
// Mass matrix M(q_a) of the mobile manipulator over nu = [v_x, v_y, omega,
// qd_a] (dynamics/whole_body_rnea.hpp): the composite rigid body algorithm
// with the planar root as joint 0 (Featherstone 6.2). The arm's sweep
// (dynamics/mass_matrix.hpp) gives its fixed-base M and, carried on through
// the mount, each column's force I_j^c S_j and the arm's composite inertia in
// B: column j of the coupling is S_b^T (I_j^c S_j), the base block
// S_b^T (I_base + I_arm) S_b.
// Full symmetric (3 + dof) x (3 + dof). Hot path: no allocation, noexcept;
// q has 3 + dof entries (only q_a is read).
#include "mobman/model/mobile_manipulator.hpp"

namespace mobman {

void whole_body_mass_matrix(const MobileManipulator& model, const VectorRef& q, WholeBodyMassMatrix& M) noexcept;

// The same, and the momentum matrix A (6 x (3 + dof)): the whole robot's
// spatial momentum (linear; angular about B's origin) in B's axes is A nu.
// Its rows (f_x, f_y, n_z) are M's base rows; its rows (f_z, n_x, n_y) are
// how the support wrench (WholeBodyWrenches::support) grows with nud, which
// the coupled plant needs for the wheels' loads (plants/whole_body_plant.hpp).
using MomentumMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxWholeBodyConfiguration>;
void whole_body_mass_matrix(const MobileManipulator& model, const VectorRef& q, WholeBodyMassMatrix& M,
                            MomentumMatrix& A) noexcept;

}  // namespace mobman
