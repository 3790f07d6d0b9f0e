#pragma once
// Joint-space mass matrix M(q) (seed 3.36) by the composite rigid body
// algorithm (Featherstone 6.2): full symmetric n x n (both triangles filled).
// Hot path: no allocation, noexcept.
#include "mobman/dynamics/rnea.hpp"
#include "mobman/spatial/inertia.hpp"

namespace mobman {

void mass_matrix(const ArmModel& model, const VectorRef& q, MatrixJ& M) noexcept;

// What the same sweep gives an arm on a moving base (the coupled mass matrix,
// dynamics/whole_body_mass_matrix.hpp): column i of `columns` is the spatial
// force (linear; moment about the parent's origin) that accelerates joints
// i..n-1's subchain by a unit qdd_i, and `composite` the whole arm's inertia,
// both in the frame in which the arm's base frame has pose `parent`.
struct ArmBaseForces {
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDof> columns;
  BodyInertia composite;
};
// Which parts of ArmBaseForces the sweep writes: all of them (the momentum
// matrix), or what a planar base's rows of the coupled M read: rows f_x, f_y
// and n_z of `columns`, composite.m, .h and .I(2, 2) (the other entries are
// left as they were).
enum class ArmBaseRows { kAll, kPlanar };
// M (dof x dof, sized by the caller) may be the arm's block of a larger matrix.
using ArmMassBlock = Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
void mass_matrix(const ArmModel& model, const VectorRef& q, ArmMassBlock M, const Pose& parent,
                 ArmBaseForces& base, ArmBaseRows rows = ArmBaseRows::kAll) noexcept;

}  // namespace mobman
