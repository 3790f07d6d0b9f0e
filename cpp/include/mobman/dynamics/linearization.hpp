#pragma once
// Linearisation of the arm's dynamics about a state (q, qd) and acceleration
// qdd (seed 3.141-3.145). With x = [q; qd] and u = tau, the forward dynamics
// qdd = M^-1 (tau - h(q, qd) [- F(qd)]) has, about (q, qd, qdd),
//   d(dx)/dt = A dx + B du,
//   A = [[0, I], [-M^-1 dtau/dq, -M^-1 (dtau/dqd [+ dF/dqd])]],  B = [[0], [M^-1]],
// the seed's (3.145) with its A^0 = M, 2B^0 = dtau/dqd, C^0 = dtau/dq (3.143).
// Friction: optional, with the derivative of the chosen model (kSmooth is
// differentiable everywhere). Derivatives are analytical (rnea_derivatives).
// Hot path: no allocation, noexcept.
#include <optional>

#include "mobman/dynamics/friction.hpp"
#include "mobman/dynamics/rnea_derivatives.hpp"

namespace mobman {

using StateMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2 * kMaxDof, 2 * kMaxDof>;
using InputMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2 * kMaxDof, kMaxDof>;

void linearize(const ArmModel& model, const VectorRef& q, const VectorRef& qd, const VectorRef& qdd, StateMatrix& A,
               InputMatrix& B, const Environment& env = Environment{},
               std::optional<FrictionModel> friction = std::nullopt) noexcept;

}  // namespace mobman
