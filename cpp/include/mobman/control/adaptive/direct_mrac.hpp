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
#include "mobman/options.hpp"

namespace mobman {

enum class DirectParametrization { kFull, kStructured };

struct DirectMracOptions {
  ReferenceModelOptions model;  // W_m (4.1)
  double lambda = kUnset;       // Lambda(s) = s + lambda of the control law (4.2) [1/s]
  double spr_pole = kUnset;     // p0 of L(s) = s + p0; 0 < p0 < 2 zeta wn (W_m L SPR) [1/s]
  DirectParametrization parametrization = DirectParametrization::kFull;
  // Prior of the plant's mass (or inertia): theta(0) = theta*(mass_initial).
  double mass_initial = kUnset, mass_lower = kUnset, mass_upper = kUnset;
  // kFull: the box around {theta*(m)} is widened by box_margin times each
  // component's largest magnitude over the priors (>= 0; theta1* does not
  // depend on m, so its box has width 2 box_margin |theta1*|; > 0 needed).
  double box_margin = kUnset;
  // Adaptation gains of the relative parameters theta_i / |theta_i*(m_mid)|
  // (4 entries, kFull) or p / m_mid (1 entry, kStructured), m_mid the middle
  // of the priors: Gamma_i = gamma_i |theta_i*(m_mid)|^2 (resp. gamma m_mid^2).
  ParameterVector gamma;
  double sigma = kUnset;      // sigma-modification towards theta(0), >= 0
  double dead_zone = kUnset;  // no adaptation while |e1| <= dead_zone [m], >= 0
  static auto fields() {
    using S = DirectMracOptions;
    using namespace options;
    return std::make_tuple(
        inline_options("model", &S::model, "reference model W_m (4.1)"),
        option("lambda", &S::lambda, positive(), "Lambda(s) = s + lambda of the control law (4.2) [1/s]"),
        option("spr_pole", &S::spr_pole, positive(), "p0 of L(s) = s + p0, in (0, 2 zeta wn) [1/s]"),
        option("parametrization", &S::parametrization, "which parameters are adapted"),
        option("mass_initial", &S::mass_initial, positive(), "prior: initial mass (or inertia)"),
        option("mass_lower", &S::mass_lower, positive(), "prior: lower bound"),
        option("mass_upper", &S::mass_upper, positive(), "prior: upper bound"),
        option("box_margin", &S::box_margin, non_negative(), "widening of the full parametrisation's box"),
        option("gamma", &S::gamma, length(1, 4), positive(), "adaptation gains of the relative parameters"),
        option("sigma", &S::sigma, non_negative(), "sigma-modification towards theta(0)"),
        option("dead_zone", &S::dead_zone, non_negative(), "no adaptation while |e1| <= dead_zone [m]"));
  }
  // gamma has 4 entries (kFull) or 1 (kStructured).
  void check(const std::string& where) const;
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
  const ReferenceModel& model() const noexcept { return model_; }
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

  ReferenceModel model_;
  DirectMracOptions opt_;
  Parameters a_, b_;  // theta*(m) = a + m b
  Parameters lower_, upper_;
  GradientEstimator estimator_;  // over theta (kFull) or p (kStructured)
};

}  // namespace mobman

namespace mobman::options {
template <>
struct EnumNames<DirectParametrization> {
  static constexpr std::pair<DirectParametrization, const char*> values[] = {
      {DirectParametrization::kFull, "full"}, {DirectParametrization::kStructured, "structured"}};
};
}  // namespace mobman::options
