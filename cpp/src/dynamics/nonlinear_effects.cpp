#include "mobman/dynamics/nonlinear_effects.hpp"

namespace mobman {

void nonlinear_effects(const ArmModel& model, const VectorRef& q, const VectorRef& qd, VectorJ& h,
                       const Environment& env) noexcept {
  const VectorJ zero = VectorJ::Zero(model.dof());
  rnea(model, q, qd, zero, h, env);
}

}  // namespace mobman
