#pragma once
// Direct model reference adaptive control of the plant y = u / (m s^2),
// m > 0 unknown (seed 4.2; "direct method" of §4.2, which the seed names and
// does not build). The controller parameters theta = [theta1, theta2, theta3,
// c0] of the control law (4.2) are adapted themselves, from the tracking
// error e1 = y - y_m, without estimating m first (the indirect form is
// IndirectMrac, control/adaptive/indirect_mrac.hpp). Derivation and stability: docs/mrac.md,
// "Direct form"; Ioannou & Sun, Robust Adaptive Control (1996), 6.3-6.4.2.
//
// Error equation. With omega = [u/(s+lambda), y/(s+lambda), y, r] and the
// matching parameters theta* (MrcGains::matching), for any input u
//   e1 = rho* W_m(s) [u - theta*^T omega],   rho* = 1/c0* = 1/(wn^2 m) > 0.
// W_m has relative degree 2 and is not SPR, so (relative degree 2 design,
// I&S 6.4.2) the law is augmented with L(s) = s + p0, 0 < p0 < 2 zeta wn,
// for which W_m(s) L(s) is strictly positive real:
//   phi = omega / (s + p0),   u = theta^T omega + dtheta/dt^T phi  (= L[theta^T phi]),
// so that e1 = rho* W_m L [(theta - theta*)^T phi], and the Lyapunov law
//   dtheta/dt = Proj(-Gamma e1 phi)   (sgn rho* = +1: m > 0)
// gives V = e^T P e / 2 + rho* (theta - theta*)^T Gamma^-1 (theta - theta*) / 2,
// dV/dt <= 0: bounded parameters, e1 in L2, e1 -> 0; theta -> theta* when r
// is sufficiently rich of order 4 (two distinct frequencies).
//
// Parametrisations (the convex projection set, from the mass priors):
//   kFull        the four parameters adapted independently (the textbook
//                direct form: the design uses only the plant's order, relative
//                degree and sign of 1/m), in the bounding box of
//                {theta*(m): m in [m_lower, m_upper]} widened by box_margin;
//   kStructured  theta = theta*(p) = a + p b (known a, b: the plant is known up
//                to m), p adapted directly with the same law on the regressor
//                b^T phi, p in [m_lower, m_upper]. One parameter, like the
//                indirect form, but adapted from the tracking error.
//
// Continuous time (derivative + output), integrated with the plant
// (sim/closed_loop.hpp): with the true parameters and adaptation off
// the closed loop is W_m exactly. Real-time safe after construction.
#include <Eigen/Core>

#include "mobman/control/adaptive/gradient_estimator.hpp"
#include "mobman/control/adaptive/indirect_mrac.hpp"
#include "mobman/control/adaptive/reference_model.hpp"

namespace mobman {

enum class DirectParametrization { kFull, kStructured };

struct DirectMracOptions {
  ReferenceModel model{10.0, 0.707};  // W_m (4.1)
  double lambda = 1.0;                // Lambda(s) = s + lambda of the control law (4.2)
  double spr_pole = 1.0;              // p0 of L(s) = s + p0; 0 < p0 < 2 zeta wn (W_m L SPR)
  DirectParametrization parametrization = DirectParametrization::kFull;
  // Prior of the plant's mass (or inertia): theta(0) = theta*(mass_initial).
  double mass_initial = 175.0, mass_lower = 100.0, mass_upper = 250.0;
  // kFull: the box around {theta*(m)} is widened by box_margin times each
  // component's largest magnitude over the priors (>= 0; theta1* does not
  // depend on m, so its box has width 2 box_margin |theta1*|; > 0 needed).
  double box_margin = 0.25;
  // Adaptation gains of the relative parameters theta_i / |theta_i*(m_mid)|
  // (4 entries, kFull) or p / m_mid (1 entry, kStructured), m_mid the middle
  // of the priors: Gamma_i = gamma_i |theta_i*(m_mid)|^2 (resp. gamma m_mid^2).
  ParameterVector gamma;
  double sigma = 0.0;      // sigma-modification towards theta(0), >= 0
  double dead_zone = 0.0;  // no adaptation while |e1| <= dead_zone [m], >= 0
};

class DirectMrac {
 public:
  // [w1 = u/(s+lambda), w2 = y/(s+lambda), phi (4), y_m, y_m', theta (4)].
  static constexpr int kStates = 12;
  using State = Eigen::Matrix<double, kStates, 1>;
  using Parameters = Eigen::Vector4d;  // [theta1, theta2, theta3, c0]

  // Validates the options: ModelError naming the field, the value and the range.
  explicit DirectMrac(const DirectMracOptions& options);

  const DirectMracOptions& options() const noexcept { return opt_; }
  // Filters and reference model at rest at output y0 (reference r = y0),
  // parameters at theta*(mass_initial).
  State initial_state(double y0 = 0.0) const noexcept;
  // theta*(m): the matching parameters (MrcGains::matching).
  Parameters ideal(double m) const noexcept;
  static Parameters parameters(const State& x) noexcept { return x.tail<4>(); }
  // The mass theta implies: least squares of theta = theta*(m) over m
  // (exact on the line theta*(m); kStructured stays on it).
  double implied_mass(const Parameters& theta) const noexcept;
  // Whether theta lies in the projection set (kStructured: on the segment).
  bool contains(const Parameters& theta, double tol = 1e-9) const noexcept;
  // Box of kFull (kStructured: the segment's bounding box).
  const Parameters& lower() const noexcept { return lower_; }
  const Parameters& upper() const noexcept { return upper_; }

  // u = theta^T omega + dtheta/dt^T phi, from the state, the measured output
  // y and the reference r.
  double control(const State& x, double y, double r) const noexcept;
  // d/dt of the controller state for the applied input u.
  State derivative(const State& x, double u, double y, double r) const noexcept;
  // Projection of the parameters onto their set (after each integration step).
  State constrain(const State& x) const noexcept;
  // Tracking error e1 = y - y_m.
  static double tracking_error(const State& x, double y) noexcept { return y - x(6); }

  // While frozen, the parameters do not move (the closed loop with fixed theta).
  void set_frozen(bool frozen) noexcept { estimator_.set_frozen(frozen); }

 private:
  Eigen::Vector4d omega(const State& x, double y, double r) const noexcept;
  Parameters theta_rate(const State& x, double y) const noexcept;

  DirectMracOptions opt_;
  Parameters a_, b_;  // theta*(m) = a + m b
  Parameters lower_, upper_;
  GradientEstimator estimator_;  // over theta (kFull) or p (kStructured)
};

}  // namespace mobman
