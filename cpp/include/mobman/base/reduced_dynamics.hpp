#pragma once
// Constrained dynamics of the skid-steer base in eta = [v_x, omega]
// (seed 3.118-3.125): the free-body model (3.117) with the nonholonomic
// constraint v_y + x_ICR omega = 0 (3.87) imposed through a Lagrange
// multiplier and projected with S^T (3.119):
//   Mbar eta_d + Cbar eta + Rbar = Bbar tau                      (3.121)
//   Mbar = [m, 0; 0, m x_ICR^2 + I]                              (3.123)
//   Cbar = m x_ICR [0, omega; -omega, x_ICR_d]                   (3.122)
//   Rbar = [sum F_s; -x_ICR sum F_l + M_r]                       (3.124, corrected)
//   Bbar = (1/r) [1, 1; -c, c]                                   (3.125)
// Rbar is S^T R with R of (3.105)-(3.108): in body-frame components its
// second row is -x_ICR times the lateral resistance plus M_r (the seed writes
// + x_ICR F_ry with F_ry in the world frame; docs/seed-errata.md). Here x_ICR
// is the model's constant nominal value (x_ICR_d = 0). Used by controllers
// (model-based feed-forward) and by the constrained plant
// (plants/constrained_plant.hpp).
#include <Eigen/Core>
#include <cmath>

#include "mobman/plants/base_measurement.hpp"
#include "mobman/base/electric_drive.hpp"
#include "mobman/base/wheel_friction.hpp"

namespace mobman {

struct ReducedDynamics {
  Eigen::Matrix2d M, C, B;
  Eigen::Vector2d R;
};

// Terms of (3.121) at eta = [v_x, omega], with ICR abscissa x_icr and rate x_icr_dot.
inline ReducedDynamics reduced_dynamics(const BaseParams& p, const Eigen::Vector2d& eta, double x_icr,
                                        double x_icr_dot = 0.0) noexcept {
  ReducedDynamics d;
  const double w = eta(1);
  d.M << p.mass, 0, 0, p.mass * x_icr * x_icr + p.yaw_inertia;
  d.C << 0, p.mass * x_icr * w, -p.mass * x_icr * w, p.mass * x_icr * x_icr_dot;
  d.B << 1, 1, -p.half_track, p.half_track;
  d.B /= p.wheel_radius;
  const GroundResistance g = ground_resistance(p, eta(0), -x_icr * w, w);  // v_y from (3.87)
  d.R << g.longitudinal, -x_icr * g.lateral + g.moment;
  return d;
}

// eta_d from (3.121) for side torques tau.
inline Eigen::Vector2d reduced_acceleration(const BaseParams& p, const Eigen::Vector2d& eta,
                                            const Eigen::Vector2d& tau, double x_icr) noexcept {
  const ReducedDynamics d = reduced_dynamics(p, eta, x_icr);
  return d.M.diagonal().cwiseInverse().cwiseProduct(d.B * tau - d.C * eta - d.R);  // Mbar is diagonal
}

}  // namespace mobman
