#include "mobman/control/base/velocity_mrac.hpp"

#include <Eigen/LU>

#include <cmath>
#include <string>

#include "mobman/model/parameter_check.hpp"
#include "mobman/sim/loop.hpp"

namespace mobman {
namespace {

void require(bool ok, const std::string& field, const std::string& what, double v) {
  if (!ok) throw ModelError(field + ": " + what + ", got " + format_value(v));
}

// Pole of the first-order model with 2 % settling time t_s: exp(-a t_s) = 0.02.
double pole_from_settling(double t_s) { return -std::log(0.02) / t_s; }

}  // namespace

void VelocityMracOptions::check(const std::string& where) const {
  if (estimator.gamma.size() != 2)
    throw ModelError(options::join(where, "estimator") + ".gamma: needs 2 entries [m, J], got " +
                     std::to_string(estimator.gamma.size()));
}

void VelocityMracOptions::check_rate(double dt, const std::string& where, const std::string& dt_key) const {
  require_declared<sim::SimulationOptions>(dt, dt_key, "dt");
  for (const auto& [k, ts] : {std::pair<const char*, double>{"settling_time_v", settling_time_v},
                              {"settling_time_w", settling_time_w}})
    require(pole_from_settling(ts) * dt < 0.5, options::join(where, k), "must be > -ln(0.02) dt / 0.5 = " +
            format_value(-std::log(0.02) * dt / 0.5) + " s", ts);
  require(current_bandwidth * dt < 1.0, options::join(where, "current_bandwidth"),
          "must be in (0, 1/dt = " + format_value(1.0 / dt) + ") rad/s", current_bandwidth);
}

VelocityMrac::VelocityMrac(const BaseParams& model, const VelocityMracOptions& options, double dt)
    : unit_((model.validate(), validate(options, "controller"), options.check_rate(dt), model)),
      opt_(options),
      dt_(dt),
      est_(options.estimator),
      drive_(model, options.current_bandwidth) {
  unit_.mass = 1.0;
  unit_loads_ = wheel_normal_loads(unit_);
  a_ << pole_from_settling(opt_.settling_time_v), pole_from_settling(opt_.settling_time_w);
  decay_ = (-a_ * dt_).array().exp().matrix();
  gain_ = (Eigen::Vector2d::Ones() - decay_) / dt_;
  // The filtered signals are sampled continuous signals: first-order hold.
  lf_ = first_order_hold_lag(opt_.filter_pole, dt_);
  B_ = reduced_dynamics(unit_, Eigen::Vector2d::Zero(), unit_.x_icr).B;
  B_inv_ = B_.inverse();  // det = 2c/r^2 != 0 (3.125)
}

void VelocityMrac::reset() noexcept {
  est_.set_estimate(opt_.estimator.initial);
  drive_.reset();
  zf_.setZero();
  ef_.setZero();
  mf_.setZero();
  known_.setZero();
  df_ = 0;
  eta_m_.setZero();
  r_.setZero();
  first_ = true;
}

void VelocityMrac::set_estimates(const Eigen::Vector2d& theta) noexcept {
  ParameterVector p = est_.estimate();
  p.head<2>() = theta;
  est_.set_estimate(p);
}

Eigen::Vector2d VelocityMrac::mass_terms(const Eigen::Vector2d& eta, double v_y) const noexcept {
  // (3.121)-(3.124) with m = 1 (Rbar = rho) and the resistance at the given
  // v_y: yaw equation minus x_ICR times the lateral one (header comment).
  const double x = unit_.x_icr, v = eta(0), w = eta(1), delta = v_y + x * w;
  const GroundResistance g = ground_resistance(unit_, v, v_y, w, unit_loads_);
  return {g.longitudinal + x * w * w - delta * w, -x * g.lateral + g.moment - x * v * w};
}

Eigen::Vector2d VelocityMrac::torque_command(const BaseMeasurement& y, const Eigen::Vector2d& eta_c,
                                             const Eigen::Vector2d& eta_ff) noexcept {
  const Eigen::Vector2d eta(y.body_velocity(0), y.body_velocity(2));
  eta_m_ = r_ + decay_.cwiseProduct(eta_m_ - r_);  // the model advanced over the last period
  const double v_y = lateral_velocity(y.body_velocity(1), eta(1));
  const double delta = v_y + unit_.x_icr * eta(1);  // the skid off (3.87)
  const Eigen::Vector2d rho = mass_terms(eta, v_y);
  // Parametric model from the torque actually applied (measured currents, 3.70)
  // and the known force.
  const Eigen::Vector2d force = B_ * side_torques(unit_, y.current) + known_;
  if (first_) {  // the signals before the first sample: constant
    force_prev_ = force;
    eta_prev_ = eta;
    rho_prev_ = rho;
    delta_prev_ = delta;
    first_ = false;
  }
  zf_ = lf_.next(zf_, force_prev_, force);
  ef_ = lf_.next(ef_, eta_prev_, eta);
  mf_ = lf_.next(mf_, rho_prev_, rho);
  force_prev_ = force;
  eta_prev_ = eta;
  df_ = lf_.next(df_, delta_prev_, delta);
  rho_prev_ = rho;
  delta_prev_ = delta;
  z_ = zf_;
  const Eigen::Vector2d s_eta = eta - opt_.filter_pole * ef_;  // s/(s+lambda) eta
  const double s_delta = delta - opt_.filter_pole * df_;       // s/(s+lambda) delta
  phi_ << s_eta(0) + mf_(0), mf_(1) - unit_.x_icr * s_delta, 0.0, s_eta(1);
  est_.set_frozen(hold_ || (opt_.freeze_when_saturated && drive_.saturated()));
  {
    const MeasurementVector zv = z_;
    const RegressorColumns Phi = phi_;
    const ParameterVector theta = est_.estimate();
    est_.set_estimate(theta + dt_ * est_.rate(theta, zv, Phi));
  }
  const Eigen::Vector2d th = estimates();
  // Reference model and certainty-equivalence matching of the sampled plant.
  r_ = eta_c;
  if (opt_.prefilter) r_ += eta_ff.cwiseQuotient(a_);
  const Eigen::Vector2d accel = gain_.cwiseProduct(r_ - eta);
  // The resistance at the middle of the hold period (the velocity predicted
  // by the model there): the held torque then matches its mean over the
  // period to second order in dt.
  // The skid delta is held over the period (its rate is not commanded), so
  // v_y there is -x_ICR omega + delta.
  const Eigen::Vector2d eta_mid = eta + 0.5 * dt_ * accel;
  const Eigen::Vector2d F = th.cwiseProduct(accel) + th(0) * mass_terms(eta_mid, delta - unit_.x_icr * eta_mid(1));
  tau_ = B_inv_ * (F - known_);
  return tau_;
}

Eigen::Vector2d VelocityMrac::step(const BaseMeasurement& y, const Eigen::Vector2d& eta_c,
                                   const Eigen::Vector2d& eta_ff) noexcept {
  return drive_.step(torque_command(y, eta_c, eta_ff), y.current, y.wheel_speed, dt_);
}

void VelocityMrac::channels(sim::Log& log) const {
  log.add({{"reference_input", 2}, {"model_velocity", 2}, {"estimates", 2}, {"regressor", 4}, {"adapting", 1}});
  drive_.channels(log);
}

void VelocityMrac::record(sim::LogRow& row) const noexcept {
  row.put(r_, eta_m_, estimates(), Eigen::Vector4d(phi_(0, 0), phi_(1, 0), phi_(0, 1), phi_(1, 1)), adapting());
  drive_.record(row);
}

}  // namespace mobman
