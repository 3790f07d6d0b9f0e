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
// |u_side| <= 2 V_bat. Vectors are [left, right]. The drive amplifier's
// protection and current loop, which act on these equations, are the drive
// stage of the controllers (control/base/drive_stage.hpp).
#include <Eigen/Core>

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

}  // namespace mobman
