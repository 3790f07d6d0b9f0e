#pragma once
// Wheel-ground resistive forces of the skid-steer base (seed 3.93-3.99,
// 3.105-3.108), corrected: each wheel's Coulomb force uses that wheel's
// normal load N_i (3.94), as (3.95) states, not the whole weight m g that
// (3.98)-(3.99) write (docs/seed-errata.md). Viscous friction is neglected
// as in the seed (mu_c N >> mu_v sigma at skid-steer speeds).
#include <Eigen/Core>
#include <cmath>

#include "mobman/base/skid_steer_kinematics.hpp"

namespace mobman {

// (3.96): smooth approximation of sgn(sigma), (2/pi) atan(k_s sigma).
inline double smooth_sign(double sigma, double k_s) noexcept { return M_2_PI * std::atan(k_s * sigma); }

// (3.94): normal load of wheels 1..4 [N].
inline Eigen::Vector4d wheel_normal_loads(const BaseParams& p) noexcept {
  const double rear = p.rear_wheel_load(), front = p.front_wheel_load();
  return {rear, front, front, rear};
}

// Resistance of the ground in the body frame for the rigid-body velocity
// (v_x, v_y, omega): [sum F_s (along x), sum F_l (along y), M_r (about z)],
// each F the force that resists the wheel's contact-point velocity (it acts
// on the body with the opposite sign). (3.107) is the moment about the CoM
// of these forces applied at the contact points.
struct GroundResistance {
  double longitudinal = 0;  // sum_i F_si [N]
  double lateral = 0;       // sum_i F_li [N]
  double moment = 0;        // M_r [N m]
};

// The resistance per newton of each wheel's normal load: column i is wheel
// i's contribution [F_s, F_l, M_r] divided by N_i, at its contact point's
// velocity ((3.98)-(3.99) are linear in the load; the coupled plant solves
// for loads that depend on the acceleration through this).
inline Eigen::Matrix<double, 3, 4> ground_resistance_per_load(const BaseParams& p, double v_x, double v_y,
                                                              double omega) noexcept {
  const Eigen::Matrix<double, 2, 4> v = wheel_contact_velocities(p, v_x, v_y, omega);
  const Eigen::Matrix<double, 2, 4> r = wheel_contact_points(p);
  Eigen::Matrix<double, 3, 4> G;
  for (int i = 0; i < 4; ++i) {
    const double fs = p.mu_longitudinal * smooth_sign(v(0, i), p.smooth_sign_gain);  // (3.99)
    const double fl = p.mu_lateral * smooth_sign(v(1, i), p.smooth_sign_gain);       // (3.98)
    G.col(i) << fs, fl, r(0, i) * fl - r(1, i) * fs;                                 // (3.107)
  }
  return G;
}

// With the normal loads N of wheels 1..4 [N] (of a base that carries a
// moving arm: dynamics/wheel_loads.hpp).
inline GroundResistance ground_resistance(const BaseParams& p, double v_x, double v_y, double omega,
                                          const Eigen::Vector4d& N) noexcept {
  const Eigen::Vector3d r = ground_resistance_per_load(p, v_x, v_y, omega) * N;
  return GroundResistance{r(0), r(1), r(2)};
}

// With the static loads of the bare base (3.94).
inline GroundResistance ground_resistance(const BaseParams& p, double v_x, double v_y, double omega) noexcept {
  return ground_resistance(p, v_x, v_y, omega, wheel_normal_loads(p));
}

}  // namespace mobman
