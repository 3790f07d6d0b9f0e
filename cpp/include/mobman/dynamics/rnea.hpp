#pragma once
// Inverse dynamics by the recursive Newton-Euler algorithm: the joint torques
//   tau = M(q) qdd + C(q, qd) qd + g(q)      (seed 3.51, rigid body only;
// friction (3.57) is dynamics/friction.hpp), for a base moving as env.base
// under gravity env.gravity. O(n), link-frame recursion (Featherstone,
// "Rigid Body Dynamics Algorithms", 5.3). Hot path: no allocation, noexcept;
// q, qd, qdd have model.dof() entries (checked at the Python boundary).
#include "mobman/dynamics/environment.hpp"
#include "mobman/model/arm_model.hpp"
#include "mobman/spatial/motion.hpp"

namespace mobman {

void rnea(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& qdd, VectorJ& tau,
          const Environment& env = Environment{}) noexcept;

// The same, and the wrench the base exerts on the arm through its base frame
// (force, moment about the base frame's origin; base-frame coordinates), the
// mount's load of the coupled dynamics (dynamics/whole_body_rnea.hpp).
void rnea(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& qdd, VectorJ& tau,
          const Environment& env, spatial::Force& base_wrench) noexcept;

}  // namespace mobman
