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
// (model-based feed-forward) and as a cheaper plant.
#include <Eigen/Core>
#include <cmath>

#include "mobman/base/base_measurement.hpp"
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

// Plant on the constrained model: state x = [X, Y, theta, v_x, omega, i_L, i_R],
// q_d = S(q) eta (3.89), eta_d from (3.121), currents from (3.71); input:
// side voltages [V]. Satisfies the Plant concept of sim/loop.hpp.
class ConstrainedPlant {
 public:
  using State = Eigen::Matrix<double, 7, 1>;
  using Input = Eigen::Vector2d;
  using Measurement = BaseMeasurement;
  static constexpr int kPositions = 3;  // x.head<3>() is integrated from the rest

  explicit ConstrainedPlant(const BaseParams& p) : p_(p) { p_.validate(); }
  const BaseParams& params() const noexcept { return p_; }

  static State state(const Eigen::Vector3d& pose, const Eigen::Vector2d& eta = Eigen::Vector2d::Zero(),
                     const Eigen::Vector2d& current = Eigen::Vector2d::Zero()) noexcept {
    State x;
    x << pose, eta, current;
    return x;
  }

  Measurement measure(const State& x) const noexcept {
    Measurement m;
    m.pose = x.head<3>();
    m.body_velocity << x(3), -p_.x_icr * x(4), x(4);
    m.current = x.tail<2>();
    m.wheel_speed = wheel_speeds(p_, x(3), x(4));
    return m;
  }

  State derivative(const State& x, const Input& u, double /*t*/) const noexcept {
    State dx;
    const Eigen::Vector2d eta = x.segment<2>(3);
    dx.head<3>() = velocity_map(x(2), p_.x_icr) * eta;
    dx.segment<2>(3) = reduced_acceleration(p_, eta, side_torques(p_, x.tail<2>()), p_.x_icr);
    dx.tail<2>() = current_rate(p_, u, x.tail<2>(), wheel_speeds(p_, x(3), x(4)));
    return dx;
  }

  // Kinetic energy eta^T Mbar eta / 2 plus the armatures' magnetic energy [J].
  double energy(const State& x) const noexcept {
    return 0.5 * p_.mass * x(3) * x(3) + 0.5 * (p_.mass * p_.x_icr * p_.x_icr + p_.yaw_inertia) * x(4) * x(4) +
           p_.armature_inductance * x.tail<2>().squaredNorm();
  }

 private:
  BaseParams p_;
};

}  // namespace mobman
