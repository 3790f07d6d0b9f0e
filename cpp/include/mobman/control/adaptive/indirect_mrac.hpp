#pragma once
// Model reference adaptive control of the plant y = u / (m s^2) with unknown
// m > 0 (seed 4.2-4.7 and 4.17-4.29, corrected: docs/seed-errata.md, chapter 4).
//
// Control law (4.2), with Lambda(s) = s + lambda:
//   u = theta1/(s+lambda) u + theta2/(s+lambda) y + theta3 y + c0 r.
// Matching the closed loop to W_m(s) = wn^2/(s^2 + 2 zeta wn s + wn^2) gives
//   theta1 = -2 zeta wn,  theta2 = 2 zeta wn lambda^2 m,
//   theta3 = -(wn^2 + 2 zeta wn lambda) m,  c0 = wn^2 m
// (for wn = 10, zeta = 0.707, lambda = 1: -14.14, 14.14 m, -114.14 m, 100 m).
// Indirect form: the same law with m replaced by its estimate, from the
// static parametric model z = m phi, z = u/(s+lf)^2, phi = s^2/(s+lf)^2 y
// (4.20-4.22), by a GradientEstimator.
//
// The controller is written in continuous time (derivative + output), so a
// simulation integrates its filters together with the plant and the closed
// loop is exactly W_m when m is known; step() is the sampled version for a
// real controller running at a fixed rate.
#include <Eigen/Core>

#include "mobman/control/adaptive/gradient_estimator.hpp"
#include "mobman/math/lti_filter.hpp"
#include "mobman/control/adaptive/reference_model.hpp"

namespace mobman {

struct MrcGains {
  double theta1 = 0.0, theta2 = 0.0, theta3 = 0.0, c0 = 0.0;
  // Exact model matching for the plant 1/(m s^2): lambda > 0 and m > 0 as
  // PlanarMracOptions and PlanarPlantOptions declare them (ModelError naming
  // lambda or m otherwise).
  static MrcGains matching(const ReferenceModel& model, double lambda, double m);
  // The same formula unchecked, for the hot path once the parameters are
  // known to be valid (and for its decomposition theta*(m) = a + m b, at m = 0).
  static MrcGains formula(const ReferenceModel& model, double lambda, double m) noexcept;
};

// Continuous-time indirect MRAC of one axis. State: [w1, w2, zf (2), pf (2)]
// with w1 = u/(s+lambda), w2 = y/(s+lambda), zf the states of
// 1/(s+lf)^2 driven by u, pf those of s^2/(s+lf)^2 driven by y.
class IndirectMrac {
 public:
  static constexpr int kStates = 6;
  using State = Eigen::Matrix<double, kStates, 1>;

  // lambda: pole of Lambda(s) (> 0); filter_pole: lf of the estimator's
  // filters (> 0; seed: 1). Throws ModelError on bad values.
  IndirectMrac(const ReferenceModel& model, double lambda, double filter_pole);

  const ReferenceModel& model() const noexcept { return model_; }
  double lambda() const noexcept { return lambda_; }

  // u from the filter states, the measured output y and the reference r, for
  // a plant-mass estimate m_hat (4.5).
  double control(const State& x, double m_hat, double y, double r) const noexcept;
  // d/dt of the filter states, given the applied input u and the output y.
  State derivative(const State& x, double u, double y) const noexcept;
  // Signals of the parametric model z = m phi (4.20).
  double z(const State& x) const noexcept;
  double phi(const State& x, double y) const noexcept;

 private:
  ReferenceModel model_;
  double lambda_;
  LtiFilter<2> z_filter_, phi_filter_;
};

}  // namespace mobman
