#pragma once
// BaseParams: the constant description of the 4-wheel skid-steering base
// (Segway RMP400, seed §2.3 and §3.3). Values live in
// python/mobman/data/rmp400.toml, each with its table number or its stated
// assumption; this struct only checks them.
//
// Frames and wheel numbering (seed Fig 3.16, eq 3.82). The body frame has its
// origin at the centre of mass, x forward, y to the left, z up. Wheel contact
// points in the body frame:
//   1 rear-left (-a, +c)   2 front-left (+b, +c)
//   3 front-right (+b, -c) 4 rear-right (-a, -c)
// so a is the distance from the CoM to the rear axle, b to the front axle and
// c half the track. "Left side" = wheels 1, 2; "right side" = wheels 3, 4.
#include <map>
#include <string>

#include "mobman/model/model_error.hpp"

namespace mobman {

struct BaseParams {
  // geometry and inertia
  double mass = 0;            // m [kg]
  double yaw_inertia = 0;     // I about the vertical axis through the CoM [kg m^2]
  double wheel_radius = 0;    // r [m] (Table 2.10: tyre diameter 53 cm)
  double half_track = 0;      // c [m] (Table 2.10: track 62 cm)
  double rear_axle = 0;       // a: CoM to rear axle [m]
  double front_axle = 0;      // b: CoM to front axle [m]
  double gravity = 0;         // g [m/s^2]
  // wheel-ground friction (3.95)-(3.99), per wheel, with the normal loads (3.94)
  double mu_lateral = 0;       // mu_lc: Coulomb coefficient of lateral skid [-]
  double mu_longitudinal = 0;  // mu_sc: rolling resistance coefficient [-]
  double smooth_sign_gain = 0; // k_s of (3.96) [s/m]
  // nominal ICR abscissa of the constrained model (3.87) [m], in [-a, b]
  double x_icr = 0;
  // electrical drive (3.63)-(3.71), per motor (one motor per wheel)
  double torque_constant = 0;      // k_t at the motor shaft [N m/A] (Table 2.10)
  double back_emf_constant = 0;    // k_e [V s/rad]
  double gear_ratio = 0;           // n [-] (Table 2.10: 24:1)
  double armature_resistance = 0;  // R_a [ohm]
  double armature_inductance = 0;  // L_a [H]
  double peak_current = 0;         // per wheel [A] (Table 2.10: 70 A)
  double continuous_current = 0;   // per wheel [A] (Table 2.10: 24 A)
  double peak_current_time = 0;    // how long the peak may be held from cold (I^2 t budget) [s]
  double battery_voltage = 0;      // per motor drive [V] (Table 2.10: 72 V)

  // Builds from key -> value (keys are the field names above); refuses unknown
  // and missing keys and invalid values with a ModelError naming the key.
  static BaseParams from_values(const std::map<std::string, double>& values);
  // Checks every field; throws ModelError naming the first bad one.
  void validate() const;

  // Derived quantities.
  double wheelbase() const noexcept { return rear_axle + front_axle; }
  // (3.94): static normal load of a rear (1, 4) and a front (2, 3) wheel [N].
  double rear_wheel_load() const noexcept { return front_axle / (2 * wheelbase()) * mass * gravity; }
  double front_wheel_load() const noexcept { return rear_axle / (2 * wheelbase()) * mass * gravity; }
  // (3.65): wheel torque per ampere of one motor [N m/A].
  double wheel_torque_per_amp() const noexcept { return gear_ratio * torque_constant; }
  double peak_wheel_torque() const noexcept { return wheel_torque_per_amp() * peak_current; }
  double continuous_wheel_torque() const noexcept { return wheel_torque_per_amp() * continuous_current; }

  // The key names, in declaration order.
  static const std::map<std::string, double BaseParams::*>& fields();
};

}  // namespace mobman
