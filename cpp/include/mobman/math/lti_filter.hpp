#pragma once
// Stable SISO filters in state space, dx/dt = A x + b u, y = c x + d u, and
// their exact discretisations: the zero-order hold (for inputs held over a
// step, such as a controller's output) and, for the first-order lag, the
// first-order hold (for sampled continuous signals, linear between samples).
// Used by the adaptive controllers (seed 4.2-4.7: 1/(s+lambda); 4.20-4.22:
// 1/(s+1)^2 and s^2/(s+1)^2; the base's MRAC filters its measured signals).
#include <Eigen/Core>
#include <cmath>
#include <string>

#include "mobman/model/model_error.hpp"

namespace mobman {

// exp(M) for a small fixed-size matrix: scaling and squaring with a Taylor
// series of the scaled matrix (norm <= 1/2, 20 terms: below double rounding).
template <int N>
Eigen::Matrix<double, N, N> matrix_exponential(const Eigen::Matrix<double, N, N>& M) noexcept {
  const double norm = M.cwiseAbs().colwise().sum().maxCoeff();
  int squarings = 0;
  if (norm > 0.5) squarings = static_cast<int>(std::ceil(std::log2(norm / 0.5)));
  const Eigen::Matrix<double, N, N> S = M / std::ldexp(1.0, squarings);
  Eigen::Matrix<double, N, N> term = Eigen::Matrix<double, N, N>::Identity(), E = term;
  for (int k = 1; k <= 20; ++k) {
    term = term * S / static_cast<double>(k);
    E += term;
  }
  for (int i = 0; i < squarings; ++i) E = E * E;
  return E;
}

// What a filter and its discretisation share: the state update A x + b u
// (dx/dt of the filter, x[k+1] of the discretisation) and the output
// y = c x + d u.
template <int N>
struct StateSpace {
  using State = Eigen::Matrix<double, N, 1>;
  Eigen::Matrix<double, N, N> A;
  State b;
  Eigen::Matrix<double, 1, N> c;
  double d = 0.0;

  double output(const State& x, double u) const noexcept { return c.dot(x) + d * u; }
};

template <int N>
struct LtiFilter : StateSpace<N> {
  using State = typename StateSpace<N>::State;
  State derivative(const State& x, double u) const noexcept { return this->A * x + this->b * u; }
};

// Exact ZOH discretisation of an LtiFilter: x[k+1] = A x[k] + b u[k] for u
// held over dt, with A = exp(A_f dt), b = int_0^dt exp(A_f s) ds b_f of the
// filter's A_f, b_f.
template <int N>
struct DiscreteLtiFilter : StateSpace<N> {
  using State = typename StateSpace<N>::State;
  State next(const State& x, double u) const noexcept { return this->A * x + this->b * u; }
};

template <int N>
DiscreteLtiFilter<N> discretize(const LtiFilter<N>& f, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw ModelError("dt: must be finite and > 0 s, got " + std::to_string(dt));
  // exp([[A_f, b_f], [0, 0]] dt) = [[A, b], [0, 1]].
  Eigen::Matrix<double, N + 1, N + 1> M = Eigen::Matrix<double, N + 1, N + 1>::Zero();
  M.template topLeftCorner<N, N>() = f.A * dt;
  M.template topRightCorner<N, 1>() = f.b * dt;
  const Eigen::Matrix<double, N + 1, N + 1> E = matrix_exponential<N + 1>(M);
  return {{E.template topLeftCorner<N, N>(), E.template topRightCorner<N, 1>(), f.c, f.d}};
}

inline void require_positive_pole(double lambda) {
  if (!(lambda > 0.0) || !std::isfinite(lambda))
    throw ModelError("lambda: filter pole must be finite and > 0 rad/s (stable), got " + std::to_string(lambda));
}

// 1/(s + lambda).
inline LtiFilter<1> first_order_lag(double lambda) {
  require_positive_pole(lambda);
  LtiFilter<1> f;
  f.A << -lambda;
  f.b << 1.0;
  f.c << 1.0;
  return f;
}

// 1/(s + lambda)^2, controllable canonical form x = [y, dy/dt].
inline LtiFilter<2> second_order_lag(double lambda) {
  require_positive_pole(lambda);
  LtiFilter<2> f;
  f.A << 0.0, 1.0, -lambda * lambda, -2.0 * lambda;
  f.b << 0.0, 1.0;
  f.c << 1.0, 0.0;
  return f;
}

// s^2/(s + lambda)^2 = 1 - (2 lambda s + lambda^2)/(s + lambda)^2: a proper
// filtered second derivative, same states as second_order_lag.
inline LtiFilter<2> second_derivative_filter(double lambda) {
  LtiFilter<2> f = second_order_lag(lambda);
  f.c << -lambda * lambda, -2.0 * lambda;
  f.d = 1.0;
  return f;
}

// First-order-hold discretisation of 1/(s + lambda) at period dt: for an
// input linear between its samples, x[k] = E x[k-1] + b_prev u[k-1] + b_now u[k]
// exactly, E = exp(-lambda dt). next() works on a scalar or on Eigen vectors
// (several signals through the same filter).
struct FirstOrderHoldLag {
  double decay = 0.0, b_prev = 0.0, b_now = 0.0;

  template <class T>
  T next(const T& x, const T& u_prev, const T& u_now) const noexcept {
    return decay * x + b_prev * u_prev + b_now * u_now;
  }
};

inline FirstOrderHoldLag first_order_hold_lag(double lambda, double dt) {
  require_positive_pole(lambda);
  if (!(dt > 0.0) || !std::isfinite(dt)) throw ModelError("dt: must be finite and > 0 s, got " + std::to_string(dt));
  FirstOrderHoldLag f;
  f.decay = std::exp(-lambda * dt);
  f.b_now = 1.0 / lambda - (1.0 - f.decay) / (lambda * lambda * dt);
  f.b_prev = (1.0 - f.decay) / lambda - f.b_now;
  return f;
}

}  // namespace mobman
