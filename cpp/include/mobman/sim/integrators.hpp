#pragma once
// Fixed-step integrators of x_dot = f(x, t) for the simulation loop
// (sim/loop.hpp). State is a fixed-size Eigen vector; no allocation.
#include <Eigen/Core>
#include <utility>

#include "mobman/options.hpp"

namespace mobman::sim {

enum class Integrator { kRk4, kSemiImplicitEuler };

// Classical 4th-order Runge-Kutta step of length h.
template <class F, class State>
State rk4_step(F&& f, const State& x, double t, double h) noexcept {
  const State k1 = f(x, t);
  const State k2 = f(State(x + (h / 2) * k1), t + h / 2);
  const State k3 = f(State(x + (h / 2) * k2), t + h / 2);
  const State k4 = f(State(x + h * k3), t + h);
  return x + (h / 6) * (k1 + 2 * k2 + 2 * k3 + k4);
}

// Semi-implicit (symplectic) Euler for a state whose first `positions`
// entries are integrated from the others (q, then its rates and any
// first-order states): the rest is stepped explicitly first, then the
// positions with their rate evaluated at the updated rest,
//   y_{k+1} = y_k + h f_y(q_k, y_k),  q_{k+1} = q_k + h f_q(q_k, y_{k+1}).
template <int positions, class F, class State>
State semi_implicit_euler_step(F&& f, const State& x, double t, double h) noexcept {
  constexpr int n = State::RowsAtCompileTime;
  static_assert(positions >= 0 && positions <= n, "positions out of range");
  State y = x;
  y.template tail<n - positions>() += h * f(x, t).template tail<n - positions>();
  const State g = f(y, t);
  y.template head<positions>() = x.template head<positions>() + h * g.template head<positions>();
  return y;
}

template <int positions, class F, class State>
State integrate_step(Integrator method, F&& f, const State& x, double t, double h) noexcept {
  return method == Integrator::kRk4 ? rk4_step(f, x, t, h) : semi_implicit_euler_step<positions>(f, x, t, h);
}

}  // namespace mobman::sim

namespace mobman::options {
template <>
struct EnumNames<sim::Integrator> {
  static constexpr std::pair<sim::Integrator, const char*> values[] = {{sim::Integrator::kRk4, "rk4"},
                                                                       {sim::Integrator::kSemiImplicitEuler,
                                                                        "semi_implicit_euler"}};
};
}  // namespace mobman::options
