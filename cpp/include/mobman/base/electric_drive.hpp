#pragma once
// Electrical drive subsystem of the skid-steer base (seed 3.63-3.71).
// One brushed DC motor with an n:1 gearbox per wheel; the two motors of a
// side are electrically and mechanically coupled (3.68)-(3.69): they carry
// the same armature current i_a and turn at the same wheel speed, so a side
// behaves as one motor with twice the resistance, inductance and EMF:
//   tau_side = 2 n k_t i_a                               (3.70)
//   u_side   = 2 L_a di_a/dt + 2 R_a i_a + 2 k_e n w      (3.71, corrected:
// w is the wheel speed; the seed's "n w_m" counts the gear twice, since
// w_m = n w by (3.66)). Each motor's drive is fed by the battery, so
// |u_side| <= 2 V_bat. Vectors are [left, right].
#include <Eigen/Core>
#include <algorithm>

#include "mobman/model/base_params.hpp"

namespace mobman {

// (3.70): side torques [N m] (sum of the side's two wheels) from the currents.
inline Eigen::Vector2d side_torques(const BaseParams& p, const Eigen::Vector2d& current) noexcept {
  return 2 * p.wheel_torque_per_amp() * current;
}

// (3.71) solved for di_a/dt, given the side voltages u and wheel speeds w.
inline Eigen::Vector2d current_rate(const BaseParams& p, const Eigen::Vector2d& u, const Eigen::Vector2d& current,
                                    const Eigen::Vector2d& w) noexcept {
  return (u - 2 * p.armature_resistance * current - 2 * p.back_emf_constant * p.gear_ratio * w) /
         (2 * p.armature_inductance);
}

inline double side_voltage_limit(const BaseParams& p) noexcept { return 2 * p.battery_voltage; }

// I^2 t protection of the drive amplifier: the current limit folds back from
// the peak to the continuous current (Table 2.10) as the thermal budget
// E_max = (i_peak^2 - i_cont^2) t_peak is used up, e' = i^2 - i_cont^2,
// e in [0, E_max]; limit = i_peak - (i_peak - i_cont) e / E_max. A cold
// drive holds the peak current for about t_peak seconds.
class CurrentLimiter {
 public:
  CurrentLimiter() = default;
  explicit CurrentLimiter(const BaseParams& p) noexcept
      : peak_(p.peak_current),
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
  CurrentController(const BaseParams& p, double bandwidth) noexcept
      : emf_(2 * p.back_emf_constant * p.gear_ratio),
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

}  // namespace mobman
