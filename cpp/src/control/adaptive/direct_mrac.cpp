#include "mobman/control/adaptive/direct_mrac.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mobman/math/lti_filter.hpp"
#include "mobman/model/model_error.hpp"

namespace mobman {
namespace {

using Parameters = DirectMrac::Parameters;

void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw ModelError(field + ": " + what);
}

Parameters ideal_parameters(const ReferenceModel& model, const DirectMracOptions& o, double m) noexcept {
  const MrcGains g = MrcGains::formula(model, o.lambda, m);
  return Parameters(g.theta1, g.theta2, g.theta3, g.c0);
}

// Bounding box of the segment {theta*(m): m in the priors}, widened by `margin`
// times each component's largest magnitude on it (sign selects the bound).
Parameters box_bound(const ReferenceModel& model, const DirectMracOptions& o, double margin, double sign) noexcept {
  const Parameters lo = ideal_parameters(model, o, o.mass_lower), hi = ideal_parameters(model, o, o.mass_upper);
  const Parameters size = lo.cwiseAbs().cwiseMax(hi.cwiseAbs());
  return sign > 0.0 ? Parameters(lo.cwiseMax(hi) + margin * size) : Parameters(lo.cwiseMin(hi) - margin * size);
}

GradientEstimatorOptions estimator_options(const ReferenceModel& model, const DirectMracOptions& o) {
  GradientEstimatorOptions e;
  const double m_mid = 0.5 * (o.mass_lower + o.mass_upper);
  if (o.parametrization == DirectParametrization::kFull) {
    const Parameters scale = ideal_parameters(model, o, m_mid).cwiseAbs();
    e.gamma = o.gamma.cwiseProduct(ParameterVector(scale.cwiseAbs2()));
    e.initial = ideal_parameters(model, o, o.mass_initial);
    e.lower = box_bound(model, o, o.box_margin, -1.0);
    e.upper = box_bound(model, o, o.box_margin, +1.0);
  } else {
    e.gamma = o.gamma * (m_mid * m_mid);
    e.initial = ParameterVector::Constant(1, o.mass_initial);
    e.lower = ParameterVector::Constant(1, o.mass_lower);
    e.upper = ParameterVector::Constant(1, o.mass_upper);
  }
  e.alpha = 0.0;  // the Lyapunov law is not normalised (rate_for_error ignores alpha)
  e.sigma = o.sigma;
  e.dead_zone = o.dead_zone;
  return e;
}

}  // namespace

void DirectMracOptions::check(const std::string& where) const {
  const auto key = [&](const char* k) { return options::join(where, k); };
  const bool full = parametrization == DirectParametrization::kFull;
  require(gamma.size() == (full ? 4 : 1), key("gamma"),
          std::string("needs ") + (full ? "4 entries (full parametrisation)" : "1 entry (structured parametrisation)") +
              ", got " + std::to_string(gamma.size()));
  const ReferenceModel w_m = model.model();  // checked before (its fields come first)
  const double limit = 2.0 * w_m.zeta() * w_m.wn();
  // W_m(s)(s + p0) = wn^2 (s + p0)/(s^2 + 2 zeta wn s + wn^2): Re at s = jw is
  // proportional to p0 wn^2 + (2 zeta wn - p0) w^2, positive for every w iff 0 < p0 < 2 zeta wn.
  require(spr_pole < limit, key("spr_pole"),
          "must lie in (0, 2 zeta wn) = (0, " + format_value(limit) + ") 1/s so that W_m(s)(s + p0) is strictly "
          "positive real, got " + format_value(spr_pole));
  require(mass_lower < mass_upper, key("mass_lower"),
          "must be < mass_upper = " + format_value(mass_upper) + ", got " + format_value(mass_lower));
  require(mass_initial >= mass_lower && mass_initial <= mass_upper, key("mass_initial"),
          "must lie in [mass_lower, mass_upper] = [" + format_value(mass_lower) + ", " + format_value(mass_upper) +
              "], got " + format_value(mass_initial));
  require(!full || box_margin > 0.0, key("box_margin"),
          "must be > 0 for the full parametrisation (theta1* does not depend on m), got " + format_value(box_margin));
}

DirectMrac::DirectMrac(const DirectMracOptions& options)
    : model_((validate(options, "controller"), options.model.model())),
      opt_(options),
      a_(ideal_parameters(model_, opt_, 0.0)),
      b_(ideal_parameters(model_, opt_, 1.0) - a_),
      lower_(box_bound(model_, opt_, opt_.parametrization == DirectParametrization::kFull ? opt_.box_margin : 0.0, -1.0)),
      upper_(box_bound(model_, opt_, opt_.parametrization == DirectParametrization::kFull ? opt_.box_margin : 0.0, +1.0)),
      estimator_(estimator_options(model_, opt_)) {}

DirectMrac::State DirectMrac::initial_state(double y0) const noexcept {
  State x = State::Zero();
  const double lam = opt_.lambda, p0 = opt_.spr_pole;
  // At rest at y0 with r = y0: u = 0, w2 = y0/lambda, phi = omega/p0.
  x(1) = y0 / lam;
  x.segment<4>(2) = Eigen::Vector4d(0.0, y0 / lam, y0, y0) / p0;
  x(6) = y0;
  x.tail<4>() = ideal(opt_.mass_initial);
  return x;
}

DirectMrac::Parameters DirectMrac::ideal(double m) const noexcept { return a_ + m * b_; }

double DirectMrac::implied_mass(const Parameters& theta) const noexcept {
  return b_.dot(theta - a_) / b_.squaredNorm();
}

bool DirectMrac::contains(const Parameters& theta, double tol) const noexcept {
  const auto scaled = [tol](double bound) { return tol * (1.0 + std::abs(bound)); };
  for (int i = 0; i < 4; ++i)
    if (theta(i) < lower_(i) - scaled(lower_(i)) || theta(i) > upper_(i) + scaled(upper_(i))) return false;
  if (opt_.parametrization == DirectParametrization::kFull) return true;
  const Parameters off = theta - ideal(implied_mass(theta));
  return off.norm() <= tol * (1.0 + theta.norm());
}

Eigen::Vector4d DirectMrac::omega(const State& x, double y, double r) const noexcept {
  return Eigen::Vector4d(x(0), x(1), y, r);
}

DirectMrac::Parameters DirectMrac::theta_rate(const State& x, double y) const noexcept {
  const double e1 = tracking_error(x, y);
  const Eigen::Vector4d phi = x.segment<4>(2);
  // sgn(rho*) = sgn(1/m) = +1: the error fed to the law is -e1.
  if (opt_.parametrization == DirectParametrization::kFull)
    return estimator_.rate_for_error(ParameterVector(parameters(x)), -e1, ParameterVector(phi));
  const double p = implied_mass(parameters(x));
  const double p_dot = estimator_.rate_for_error(ParameterVector::Constant(1, p), -e1,
                                                 ParameterVector::Constant(1, b_.dot(phi)))(0);
  return b_ * p_dot;
}

double DirectMrac::control(const State& x, double y, double r) const noexcept {
  // u = L(s)[theta^T phi] = theta^T omega + dtheta/dt^T phi (I&S 6.4.2).
  return parameters(x).dot(omega(x, y, r)) + theta_rate(x, y).dot(x.segment<4>(2));
}

DirectMrac::State DirectMrac::derivative(const State& x, double u, double y, double r) const noexcept {
  const double w = model_.wn(), z = model_.zeta();
  State d;
  d(0) = -opt_.lambda * x(0) + u;
  d(1) = -opt_.lambda * x(1) + y;
  d.segment<4>(2) = -opt_.spr_pole * x.segment<4>(2) + omega(x, y, r);
  d(6) = x(7);
  d(7) = w * w * (r - x(6)) - 2.0 * z * w * x(7);
  d.tail<4>() = theta_rate(x, y);
  return d;
}

DirectMrac::State DirectMrac::constrain(const State& x) const noexcept {
  State c = x;
  if (opt_.parametrization == DirectParametrization::kFull) {
    c.tail<4>() = estimator_.project(ParameterVector(parameters(x)));
  } else {
    const double p = std::clamp(implied_mass(parameters(x)), opt_.mass_lower, opt_.mass_upper);
    c.tail<4>() = ideal(p);
  }
  return c;
}

}  // namespace mobman
