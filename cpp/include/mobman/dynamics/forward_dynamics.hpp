#pragma once
// Forward dynamics: the joint accelerations qdd = M(q)^-1 (tau - C qd - g)
// (seed 3.51 solved for qdd) of the rigid arm under joint torques tau and the
// environment env (friction is not included: subtract dynamics/friction.hpp's
// F(qd) from tau). Two algorithms, same result:
//  - forward_dynamics_aba: articulated-body algorithm, O(n) (Featherstone 7.3);
//  - forward_dynamics_cholesky: CRBA + RNEA bias + Cholesky solve, O(n^3).
// forward_dynamics is Cholesky up to 7 joints (on the 7-DOF LWA3 ~5 % faster
// than ABA in the portable build, bench/RESULTS.md) and ABA for longer
// chains. Hot path: no allocation, noexcept.
#include "mobman/dynamics/rnea.hpp"

namespace mobman {

void forward_dynamics_aba(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
                          VectorJ& qdd, const Environment& env = Environment{}) noexcept;
void forward_dynamics_cholesky(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
                               VectorJ& qdd, const Environment& env = Environment{}) noexcept;
void forward_dynamics(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
                      VectorJ& qdd, const Environment& env = Environment{}) noexcept;

}  // namespace mobman
