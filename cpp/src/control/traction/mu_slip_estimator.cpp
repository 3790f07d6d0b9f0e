#include "mobman/control/traction/mu_slip_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mobman/model/model_error.hpp"
#include "mobman/model/parameter_check.hpp"

namespace mobman {

void MuSlipEstimatorOptions::check(const std::string& where) const {
  if (!(covariance_bound >= 2.0 * covariance_initial))
    throw ModelError(options::join(where, "covariance_bound") + ": must be >= 2 covariance_initial = " +
                     format_value(2.0 * covariance_initial) + ", got " + format_value(covariance_bound));
  if (!(peak_lower < peak_upper))
    throw ModelError(options::join(where, "peak_lower") + ": must be < peak_upper = " + format_value(peak_upper) +
                     ", got " + format_value(peak_lower));
}

MuSlipEstimator::MuSlipEstimator(const MuSlipEstimatorOptions& options, const WheelDynamics& wheel, double dt,
                                 const std::string& where)
    : opt_((validate(options, where), options)), wheel_(wheel) {
  require_in(wheel.inertia, "wheel_inertia", options::positive());
  require_in(wheel.damping, "wheel_damping", options::non_negative());
  require_in(wheel.radius, "wheel_radius", options::positive());
  require_in(dt, "dt", options::positive());
  decay_ = std::exp(-dt / opt_.filter_time);
  reset(0.0);
}

void MuSlipEstimator::reset(double omega0) noexcept {
  for (Model& m : bank_) {
    m.theta = Eigen::Vector2d(opt_.prior(0), opt_.prior(1));
    m.p = opt_.covariance_initial * Eigen::Matrix2d::Identity();
    m.cost = 0.0;
  }
  omega_f_ = omega_prev_ = omega0;
  kappa_prev_ = 0.0;
  tau_f_ = wheel_.damping * omega0;
  kappa_f_ = 0.0;
  est_ = MuSlipEstimate{};
  set_peak();
}

void MuSlipEstimator::learn(Model& m, double c2, double s, double y) noexcept {
  const Eigen::Vector2d phi(1.0 - std::exp(-c2 * s), -s);
  const double e = y - m.theta.dot(phi);
  const Eigen::Vector2d pphi = m.p * phi;
  const Eigen::Vector2d k = pphi / (opt_.forgetting + phi.dot(pphi));
  m.theta += k * e;
  m.theta(1) = std::max(m.theta(1), 0.0);  // c3 >= 0: the curve never rises linearly
  m.p = (m.p - k * pphi.transpose()) / opt_.forgetting;
  m.p = 0.5 * (m.p + m.p.transpose());
  const double trace = m.p.trace();
  if (trace > opt_.covariance_bound) m.p *= opt_.covariance_bound / trace;
  m.cost = opt_.forgetting * m.cost + e * e;
}

void MuSlipEstimator::set_peak() noexcept {
  int best = 0;
  for (int j = 1; j < shapes(); ++j)
    if (bank_[j].cost < bank_[best].cost) best = j;
  const double c2 = opt_.shapes(best), c1 = bank_[best].theta(0), c3 = bank_[best].theta(1);
  double s = opt_.peak_upper;  // c3 = 0: the curve only rises
  if (c3 > 0.0) s = c1 * c2 > c3 ? std::log(c1 * c2 / c3) / c2 : opt_.peak_lower;
  s = std::clamp(s, opt_.peak_lower, opt_.peak_upper);
  est_.shape = best;
  est_.peak_slip = s;
  est_.peak_mu = c1 * (1.0 - std::exp(-c2 * s)) - c3 * s;
  est_.slip_limit = opt_.limit_fraction * s;
}

const MuSlipEstimate& MuSlipEstimator::update(double omega, double tau, double fz, double kappa) noexcept {
  // tau was held over the period (exact for the low-pass); omega and kappa by their ends' mean,
  // which keeps omega_f's lag at T (to second order in dt), as tau_f's.
  tau_f_ = decay_ * tau_f_ + (1.0 - decay_) * tau;
  omega_f_ = decay_ * omega_f_ + (1.0 - decay_) * 0.5 * (omega + omega_prev_);
  kappa_f_ = decay_ * kappa_f_ + (1.0 - decay_) * 0.5 * (kappa + kappa_prev_);
  omega_prev_ = omega;
  kappa_prev_ = kappa;
  const double accel = (omega - omega_f_) / opt_.filter_time;  // d omega_f / dt
  const double force = (tau_f_ - wheel_.damping * omega_f_ - wheel_.inertia * accel) / wheel_.radius;
  est_.slip = kappa_f_;
  est_.mu = fz > 0.0 ? force / fz : 0.0;
  const double s = std::abs(kappa_f_);
  if (fz > 0.0 && s >= opt_.slip_dead_zone && std::isfinite(est_.mu)) {
    const double y = std::copysign(1.0, kappa_f_) * est_.mu;
    for (int j = 0; j < shapes(); ++j) learn(bank_[j], opt_.shapes(j), s, y);
    set_peak();
  }
  return est_;
}

}  // namespace mobman
