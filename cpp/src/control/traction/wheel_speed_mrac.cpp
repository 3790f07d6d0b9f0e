#include "mobman/control/traction/wheel_speed_mrac.hpp"

#include <algorithm>
#include <cmath>

#include "mobman/model/model_error.hpp"
#include "mobman/model/parameter_check.hpp"

namespace mobman {
namespace {

GradientEstimatorOptions estimator_options(const WheelSpeedMracOptions& o) {
  const double a = o.pole;
  GradientEstimatorOptions e;
  e.gamma = o.gamma;
  e.initial = ParameterVector(4);
  e.initial << a * o.inertia_initial, o.damping - a * o.inertia_initial, 0.0, 1.0 / o.inertia_initial;
  e.lower = ParameterVector(4);
  e.upper = ParameterVector(4);
  // theta_2* = b_e - a J_e: the box of J_e, and b_e in [0, 2 b] around the nominal damping.
  e.lower << a * o.inertia_lower, -a * o.inertia_upper, -o.bias_bound, 1.0 / o.inertia_upper;
  e.upper << a * o.inertia_upper, 2.0 * o.damping - a * o.inertia_lower, o.bias_bound, 1.0 / o.inertia_lower;
  e.alpha = o.alpha;
  e.sigma = o.sigma;
  e.dead_zone = 0.0;
  return e;
}

}  // namespace

void WheelSpeedMracOptions::check(const std::string& where) const {
  if (!(inertia_lower < inertia_upper))
    throw ModelError(options::join(where, "inertia_lower") + ": must be < inertia_upper = " +
                     format_value(inertia_upper) + ", got " + format_value(inertia_lower));
  if (!(inertia_initial >= inertia_lower && inertia_initial <= inertia_upper))
    throw ModelError(options::join(where, "inertia_initial") + ": must lie in [inertia_lower, inertia_upper] = [" +
                     format_value(inertia_lower) + ", " + format_value(inertia_upper) + "], got " +
                     format_value(inertia_initial));
}

WheelSpeedMrac::WheelSpeedMrac(const WheelSpeedMracOptions& options, double dt, const std::string& where)
    : opt_((validate(options, where), options)), estimator_(estimator_options(opt_)) {
  require_in(dt, "dt", options::positive());
  dt_ = dt;
  decay_ = std::exp(-opt_.pole * dt);
  gain_ = (1.0 - decay_) / opt_.pole;
}

WheelSpeedMrac::Parameters WheelSpeedMrac::ideal(double inertia, double damping, double road_torque) const noexcept {
  const double a = opt_.pole;
  return Parameters(a * inertia, damping - a * inertia, road_torque / opt_.bias_regressor, 1.0 / inertia);
}

void WheelSpeedMrac::reset(double omega0) noexcept {
  estimator_.set_estimate(estimator_.options().initial);
  omega_m_ = omega0;
  // At rest the filters hold W[c] = c / a of constant signals.
  zeta_ = regressor(omega0, omega0) / opt_.pole;
  w_tau_ = parameters().head<3>().dot(regressor(omega0, omega0)) / opt_.pole;
}

double WheelSpeedMrac::command(double omega, double r) noexcept {
  const Parameters th = parameters();
  const double xi = th.head<3>().dot(zeta_) - w_tau_;
  const double m2 = 1.0 + opt_.alpha * (zeta_.squaredNorm() + xi * xi);
  const double eps = (tracking_error(omega) + th(3) * xi) / m2;
  ParameterVector phi(4);
  phi << zeta_, xi;
  // sgn(rho*) = +1: the law is -eps [zeta; xi] (rate_for_error's error is -eps).
  const ParameterVector rate = estimator_.rate_for_error(estimator_.estimate(), -eps, phi);
  estimator_.set_estimate(estimator_.estimate() + dt_ * rate);
  return parameters().head<3>().dot(regressor(omega, r));
}

void WheelSpeedMrac::advance(double tau_applied, double omega, double r) noexcept {
  omega_m_ = decay_ * omega_m_ + (1.0 - decay_) * r;
  zeta_ = decay_ * zeta_ + gain_ * regressor(omega, r);
  w_tau_ = decay_ * w_tau_ + gain_ * tau_applied;
}

WheelPi::WheelPi(const WheelPiOptions& options, double dt, const std::string& where) {
  validate(options, where);
  require_in(dt, "dt", options::positive());
  kp_ = 2.0 * options.inertia * options.bandwidth;
  ki_ = options.inertia * options.bandwidth * options.bandwidth;
  dt_ = dt;
}

double WheelPi::command(double error, double limit) noexcept {
  const double raw = kp_ * error + ki_ * integral_;
  const double tau = std::clamp(raw, -limit, limit);
  // Back-calculation: the integral unwinds by what the limit cut (tracking gain K_i / K_p).
  integral_ += dt_ * (error + (tau - raw) / kp_);
  return tau;
}

}  // namespace mobman
