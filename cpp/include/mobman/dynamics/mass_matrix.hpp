#pragma once
// Joint-space mass matrix M(q) (seed 3.36) by the composite rigid body
// algorithm (Featherstone 6.2): full symmetric n x n (both triangles filled).
// Hot path: no allocation, noexcept.
#include "mobman/dynamics/rnea.hpp"

namespace mobman {

void mass_matrix(const ArmModel& model, const VectorRef& q, MatrixJ& M) noexcept;

}  // namespace mobman
