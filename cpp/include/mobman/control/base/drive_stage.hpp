#pragma once
// The drive stage of the skid-steer base's controllers: a side torque demand
// [N m] -> current reference (3.70) -> the amplifier's current limit (I^2 t
// fold-back) -> side voltage from the current loop (3.71). Every velocity
// loop of the base (PI on the reduced model, the adaptive MRAC) ends in it;
// a traction controller is another user of the same stage. Vectors are
// [left, right]. Real-time safe: noexcept, no allocation after construction.
#include <Eigen/Core>
#include <algorithm>

#include "mobman/base/electric_drive.hpp"
#include "mobman/model/parameter_check.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

// The allowed bandwidths w_c of the current loop [rad/s], declared here once:
// every options struct with a current_bandwidth reads it.
inline options::Domain current_bandwidth_domain() { return options::positive(); }

// I^2 t protection of the drive amplifier: the current limit folds back from
// the peak to the continuous current (Table 2.10) as the thermal budget
// E_max = (i_peak^2 - i_cont^2) t_peak is used up, e' = i^2 - i_cont^2,
// e in [0, E_max]; limit = i_peak - (i_peak - i_cont) e / E_max. A cold
// drive holds the peak current for about t_peak seconds. The constructors
// check their parameters (ModelError naming the key).
class CurrentLimiter {
 public:
  CurrentLimiter() = default;
  explicit CurrentLimiter(const BaseParams& p)
      : peak_((p.validate(), p.peak_current)),
        cont_(p.continuous_current),
        budget_((p.peak_current * p.peak_current - p.continuous_current * p.continuous_current) *
                p.peak_current_time) {}

  void reset() noexcept { used_.setZero(); }
  // Current limit of each side now [A].
  Eigen::Vector2d limit() const noexcept {
    if (budget_ <= 0) return Eigen::Vector2d::Constant(cont_);
    return (peak_ - (peak_ - cont_) * used_.array() / budget_).matrix();
  }
  // Advances the thermal state by dt with the currents i that flowed.
  void update(const Eigen::Vector2d& i, double dt) noexcept {
    for (int s = 0; s < 2; ++s)
      used_(s) = std::clamp(used_(s) + dt * (i(s) * i(s) - cont_ * cont_), 0.0, budget_);
  }
  const Eigen::Vector2d& used() const noexcept { return used_; }

 private:
  double peak_ = 0, cont_ = 0, budget_ = 0;
  Eigen::Vector2d used_ = Eigen::Vector2d::Zero();
};

// Current loop of the drive amplifier: PI on the current error with the
// back-EMF as feed-forward, gains placed for a first-order closed loop of
// bandwidth w_c (the PI zero cancels the armature's L/R pole):
// K_p = 2 L_a w_c, K_i = 2 R_a w_c. No resistive feed-forward: with it the
// sampled loop overshoots a current step by ~15 % at 1 kHz (the integral
// already supplies R i). Output clamped to the battery (integrator frozen
// while clamped: anti-windup).
class CurrentController {
 public:
  CurrentController() = default;
  CurrentController(const BaseParams& p, double bandwidth)
      : emf_((p.validate(), require_in(bandwidth, "current_bandwidth", current_bandwidth_domain()),
              2 * p.back_emf_constant * p.gear_ratio)),
        kp_(2 * p.armature_inductance * bandwidth),
        ki_(2 * p.armature_resistance * bandwidth),
        u_max_(side_voltage_limit(p)) {}

  void reset() noexcept { integral_.setZero(); }
  // Side voltages [V] driving the currents towards i_ref given the measured
  // currents and wheel speeds; dt is the control period.
  Eigen::Vector2d step(const Eigen::Vector2d& i_ref, const Eigen::Vector2d& i, const Eigen::Vector2d& w,
                       double dt) noexcept {
    Eigen::Vector2d u;
    for (int s = 0; s < 2; ++s) {
      const double e = i_ref(s) - i(s);
      const double raw = emf_ * w(s) + kp_ * e + ki_ * (integral_(s) + dt * e);
      u(s) = std::clamp(raw, -u_max_, u_max_);
      if (u(s) == raw) integral_(s) += dt * e;
    }
    return u;
  }

 private:
  double emf_ = 0, kp_ = 0, ki_ = 0, u_max_ = 0;
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero();
};

// Torque demand -> limited current reference -> side voltages, one control
// period at a time: step() computes i_ref = clamp(tau / (2 n k_t), +-limit)
// with the limit the I^2 t limiter allows now, the current loop's voltages
// for i_ref, and advances the limiter with the measured currents.
class DriveStage {
 public:
  DriveStage() = default;
  DriveStage(const BaseParams& p, double current_bandwidth)
      : torque_per_amp_(p.wheel_torque_per_amp()), limiter_(p), current_(p, current_bandwidth) {}

  void reset() noexcept {
    limiter_.reset();
    current_.reset();
    saturated_ = false;
  }

  // Side voltages [V] realising the side torque demand tau [N m], given the
  // measured currents [A] and wheel speeds [rad/s]; dt is the control period.
  Eigen::Vector2d step(const Eigen::Vector2d& tau, const Eigen::Vector2d& current, const Eigen::Vector2d& wheel_speed,
                       double dt) noexcept {
    const Eigen::Vector2d limit = limiter_.limit();
    demand_ = tau;
    const Eigen::Vector2d i_raw = tau / (2 * torque_per_amp_);
    i_ref_ = i_raw.cwiseMax(-limit).cwiseMin(limit);
    saturated_ = !(i_ref_ == i_raw);
    const Eigen::Vector2d u = current_.step(i_ref_, current, wheel_speed, dt);
    limiter_.update(current, dt);
    return u;
  }

  const Eigen::Vector2d& current_reference() const noexcept { return i_ref_; }  // after limiting [A]
  Eigen::Vector2d current_limit() const noexcept { return limiter_.limit(); }   // for the next period [A]
  // Whether the last step clamped a current reference.
  bool saturated() const noexcept { return saturated_; }

  const Eigen::Vector2d& torque_demand() const noexcept { return demand_; }    // the last tau [N m]

  // torque_demand (before the limits) [N m], current_reference [A],
  // current_limit [A], saturated (1 while clamped).
  void channels(sim::Log& log) const {
    log.add({{"torque_demand", 2}, {"current_reference", 2}, {"current_limit", 2}, {"saturated", 1}});
  }
  void record(sim::LogRow& row) const noexcept { row.put(demand_, i_ref_, current_limit(), saturated_); }

 private:
  double torque_per_amp_ = 0;
  CurrentLimiter limiter_;
  CurrentController current_;
  Eigen::Vector2d demand_ = Eigen::Vector2d::Zero(), i_ref_ = Eigen::Vector2d::Zero();
  bool saturated_ = false;
};

}  // namespace mobman
