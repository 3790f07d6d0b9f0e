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

#include "mobman/model/model_domain.hpp"
#include "mobman/model/model_error.hpp"
#include "mobman/options.hpp"

namespace mobman {

struct BaseParams {
  // geometry and inertia
  double mass = kUnset;            // m [kg]
  double yaw_inertia = kUnset;     // I about the vertical axis through the CoM [kg m^2]
  double wheel_radius = kUnset;    // r [m] (Table 2.10: tyre diameter 53 cm)
  double half_track = kUnset;      // c [m] (Table 2.10: track 62 cm)
  double rear_axle = kUnset;       // a: CoM to rear axle [m]
  double front_axle = kUnset;      // b: CoM to front axle [m]
  double gravity = kUnset;         // g [m/s^2]
  // wheel-ground friction (3.95)-(3.99), per wheel, with the normal loads (3.94)
  double mu_lateral = kUnset;       // mu_lc: Coulomb coefficient of lateral skid [-]
  double mu_longitudinal = kUnset;  // mu_sc: rolling resistance coefficient [-]
  double smooth_sign_gain = kUnset; // k_s of (3.96) [s/m]
  // nominal ICR abscissa of the constrained model (3.87) [m], in [-a, b]
  double x_icr = kUnset;
  // electrical drive (3.63)-(3.71), per motor (one motor per wheel)
  double torque_constant = kUnset;      // k_t at the motor shaft [N m/A] (Table 2.10)
  double back_emf_constant = kUnset;    // k_e [V s/rad]
  double gear_ratio = kUnset;           // n [-] (Table 2.10: 24:1)
  double armature_resistance = kUnset;  // R_a [ohm]
  double armature_inductance = kUnset;  // L_a [H]
  double peak_current = kUnset;         // per wheel [A] (Table 2.10: 70 A)
  double continuous_current = kUnset;   // per wheel [A] (Table 2.10: 24 A)
  double peak_current_time = kUnset;    // how long the peak may be held from cold (I^2 t budget) [s]
  double battery_voltage = kUnset;      // per motor drive [V] (Table 2.10: 72 V)

  // The declaration (mobman/options.hpp): each key in the table of the
  // vehicle file that holds it ([geometry], [friction], [drive]), so that an
  // error names it as written ("geometry.mass: must be ..."). Masses,
  // inertias and lengths within the model's numeric domain
  // (model/model_domain.hpp).
  static auto fields() {
    using S = BaseParams;
    using namespace options;
    namespace md = model_domain;
    const Domain length = {0.0, md::kLength, true, false}, offset = between(0.0, md::kLength);
    auto geometry = [](auto f) { return in_table("geometry", f); };
    auto friction = [](auto f) { return in_table("friction", f); };
    auto drive = [](auto f) { return in_table("drive", f); };
    return std::make_tuple(
        geometry(option("mass", &S::mass, between(md::kMassMin, md::kMassMax), "m [kg]")),
        geometry(option("yaw_inertia", &S::yaw_inertia, between(md::kInertiaMin, md::kInertiaMax),
                        "I about the vertical axis through the CoM [kg m^2]")),
        geometry(option("wheel_radius", &S::wheel_radius, length, "r [m]")),
        geometry(option("half_track", &S::half_track, length, "c, half the track [m]")),
        geometry(option("rear_axle", &S::rear_axle, offset, "a, CoM to the rear axle [m]")),
        geometry(option("front_axle", &S::front_axle, offset, "b, CoM to the front axle [m]")),
        geometry(option("gravity", &S::gravity, positive(), "g [m/s^2]")),
        friction(option("mu_lateral", &S::mu_lateral, positive(), "mu_lc, Coulomb coefficient of lateral skid [-]")),
        friction(option("mu_longitudinal", &S::mu_longitudinal, non_negative(),
                        "mu_sc, rolling resistance coefficient [-]")),
        friction(option("smooth_sign_gain", &S::smooth_sign_gain, positive(), "k_s of (3.96) [s/m]")),
        friction(option("x_icr", &S::x_icr, finite(), "nominal ICR abscissa of (3.87), in [-a, b] [m]")),
        drive(option("torque_constant", &S::torque_constant, positive(), "k_t at the motor shaft [N m/A]")),
        drive(option("back_emf_constant", &S::back_emf_constant, positive(), "k_e [V s/rad]")),
        drive(option("gear_ratio", &S::gear_ratio, positive(), "n [-]")),
        drive(option("armature_resistance", &S::armature_resistance, positive(), "R_a [ohm]")),
        drive(option("armature_inductance", &S::armature_inductance, positive(), "L_a [H]")),
        drive(option("peak_current", &S::peak_current, positive(), "per wheel [A]")),
        drive(option("continuous_current", &S::continuous_current, positive(), "per wheel [A], <= peak_current")),
        drive(option("peak_current_time", &S::peak_current_time, positive(),
                     "how long the peak may be held from cold (I^2 t budget) [s]")),
        drive(option("battery_voltage", &S::battery_voltage, positive(), "per motor drive [V]")));
  }
  // The rules between fields (a + b > 0, mu_sc < mu_lc, x_icr in [-a, b],
  // continuous <= peak current), naming keys under `where`.
  void check(const std::string& where) const;

  // Builds from "table.key" -> value (a vehicle file's keys with their
  // tables, io/number_table.hpp); refuses unknown and missing keys and invalid
  // values with a ModelError naming the key.
  static BaseParams from_values(const std::map<std::string, double>& values);
  // Checks every field against its declaration; throws ModelError naming the first bad one.
  void validate(const std::string& where = "") const;

  // Derived quantities.
  double wheelbase() const noexcept { return rear_axle + front_axle; }
  // (3.94): static normal load of a rear (1, 4) and a front (2, 3) wheel [N].
  double rear_wheel_load() const noexcept { return front_axle / (2 * wheelbase()) * mass * gravity; }
  double front_wheel_load() const noexcept { return rear_axle / (2 * wheelbase()) * mass * gravity; }
  // (3.65): wheel torque per ampere of one motor [N m/A].
  double wheel_torque_per_amp() const noexcept { return gear_ratio * torque_constant; }
  double peak_wheel_torque() const noexcept { return wheel_torque_per_amp() * peak_current; }
  double continuous_wheel_torque() const noexcept { return wheel_torque_per_amp() * continuous_current; }
};

}  // namespace mobman
