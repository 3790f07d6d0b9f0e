#pragma once
// Classical fourth-order Runge-Kutta step for dx/dt = f(t, x): local error
// O(dt^5), global O(dt^4). Generic: State is any vector type with +, and
// scalar * (fixed-size or bounded Eigen vectors keep it allocation-free);
// f(t, x) returns dx/dt as a State (or an expression convertible to one).
namespace mobman {

template <class F, class State>
State rk4_step(F&& f, const State& x, double t, double dt) noexcept(noexcept(f(t, x))) {
  const State k1 = f(t, x);
  const State x2 = x + (0.5 * dt) * k1;
  const State k2 = f(t + 0.5 * dt, x2);
  const State x3 = x + (0.5 * dt) * k2;
  const State k3 = f(t + 0.5 * dt, x3);
  const State x4 = x + dt * k3;
  const State k4 = f(t + dt, x4);
  return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace mobman
