#pragma once
// Nonlinear effects h(q, qd) = C(q, qd) qd + g(q) (seed 3.51 without M qdd),
// plus the base-motion terms of env: the RNEA at zero joint acceleration.
// Hot path: no allocation, noexcept.
#include "mobman/dynamics/rnea.hpp"

namespace mobman {

void nonlinear_effects(const ArmModel& model, const VectorRef& q, const VectorRef& qd, VectorJ& h,
                       const Environment& env = Environment{}) noexcept;

}  // namespace mobman
