#pragma once
// Dynamic velocity controller of the skid-steer base on the reduced model
// (3.121): computed torque with PI feedback on the velocity error,
//   tau = Bbar^-1 [ Mbar (eta_d_dot + K_p e + K_i int e) + Cbar eta + Rbar(eta) ],
//   e = eta_c - eta,
// where Mbar, Cbar, Rbar, Bbar are the controller's model (its own
// BaseParams, which may differ from the plant's). With an exact model the
// velocity error obeys e_dot + K_p e + K_i int e = eta_c_dot - eta_d_dot,
// a stable second-order filter. The side torques go through the drive stage
// (control/base/drive_stage.hpp: current reference, I^2 t limit, current
// loop). The integrator is frozen while the current is limited (anti-windup).
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <string>

#include "mobman/plants/base_measurement.hpp"
#include "mobman/base/reduced_dynamics.hpp"
#include "mobman/control/base/drive_stage.hpp"
#include "mobman/options.hpp"
#include "mobman/sim/loop.hpp"

namespace mobman {

struct VelocityControllerGains {
  double bandwidth = kUnset;          // K_p = bandwidth [1/s] (both rows)
  double integral = kUnset;           // K_i [1/s^2], >= 0
  double current_bandwidth = kUnset;  // w_c of the drive's current loop [rad/s]
  bool model_feedforward = true;      // include Cbar eta + Rbar (else pure PI through Mbar)
  static auto fields() {
    using S = VelocityControllerGains;
    using namespace options;
    return std::make_tuple(option("velocity_bandwidth", &S::bandwidth, positive(), "K_p of the velocity loop [1/s]"),
                           option("velocity_integral", &S::integral, non_negative(), "K_i of the velocity loop [1/s^2]"),
                           option("current_bandwidth", &S::current_bandwidth, current_bandwidth_domain(),
                                  "bandwidth of the drive's current loop [rad/s]"),
                           option("model_feedforward", &S::model_feedforward, "Cbar eta + Rbar of (3.121) fed forward"));
  }
  // The discrete loops at period dt: each bandwidth below the sampling rate;
  // errors name where.<key> and dt_key (the table and key of dt).
  void check_rate(double dt, const std::string& where = "controller", const std::string& dt_key = "dt") const;
};

inline void VelocityControllerGains::check_rate(double dt, const std::string& where, const std::string& dt_key) const {
  require_declared<sim::SimulationOptions>(dt, dt_key, "dt");
  if (!(bandwidth * dt < 0.5))
    options::refuse(options::join(where, "velocity_bandwidth"),
                    "must be < 0.5/dt = " + format_value(0.5 / dt) + ", got " + format_value(bandwidth));
  if (!(current_bandwidth * dt < 1.0))
    options::refuse(options::join(where, "current_bandwidth"),
                    "must be < 1/dt = " + format_value(1.0 / dt) + ", got " + format_value(current_bandwidth));
}

class VelocityController {
 public:
  VelocityController() = default;
  // Checks model, gains and dt first (ModelError naming controller.<key> or dt).
  VelocityController(const BaseParams& model, const VelocityControllerGains& g, double dt)
      : p_(checked(model, g, dt)), g_(g), dt_(dt), drive_(model, g.current_bandwidth) {}

  void reset() noexcept {
    integral_.setZero();
    drive_.reset();
  }

  // Side voltages [V] for the velocity command eta_c and its feed-forward
  // acceleration eta_ff, given the measurement. Real-time safe.
  Eigen::Vector2d step(const BaseMeasurement& m, const Eigen::Vector2d& eta_c, const Eigen::Vector2d& eta_ff) noexcept {
    const Eigen::Vector2d eta(m.body_velocity(0), m.body_velocity(2));
    const Eigen::Vector2d e = eta_c - eta;
    const ReducedDynamics d = reduced_dynamics(p_, eta, p_.x_icr);
    Eigen::Vector2d rhs = d.M * (eta_ff + g_.bandwidth * e + g_.integral * (integral_ + dt_ * e));
    if (g_.model_feedforward) rhs += d.C * eta + d.R;
    tau_ = d.B.inverse() * rhs;  // Bbar is 2x2 and invertible (det = 2c/r^2)
    const Eigen::Vector2d u = drive_.step(tau_, m.current, m.wheel_speed, dt_);
    if (!drive_.saturated()) integral_ += dt_ * e;  // anti-windup
    return u;
  }

  // The drive stage's channels, torque_demand (before the limits) [N m] first.
  void channels(sim::Log& log) const { drive_.channels(log); }
  void record(sim::LogRow& row) const noexcept { drive_.record(row); }

  const Eigen::Vector2d& torque_demand() const noexcept { return tau_; }       // before limiting [N m]
  const Eigen::Vector2d& current_reference() const noexcept { return drive_.current_reference(); }  // [A]
  Eigen::Vector2d current_limit() const noexcept { return drive_.current_limit(); }

 private:
  static const BaseParams& checked(const BaseParams& model, const VelocityControllerGains& g, double dt) {
    model.validate();
    validate(g, "controller");
    g.check_rate(dt);
    return model;
  }

  BaseParams p_;
  VelocityControllerGains g_;
  double dt_ = 0;
  DriveStage drive_;
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero(), tau_ = Eigen::Vector2d::Zero();
};

}  // namespace mobman
