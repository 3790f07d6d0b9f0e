#pragma once
// Simulation plant of the skid-steer base: free-body planar dynamics (3.117)
//   M q_dd + R(q_d) = B(q) tau
// with the ground resistance R computed wheel by wheel from each contact
// point's velocity (3.95)-(3.99, corrected to per-wheel loads) and the smooth
// sign (3.96), driven by the electrical drive (3.70)-(3.71). No kinematic
// constraint is imposed: the lateral skid and the ICR emerge from friction.
// Wheels roll without longitudinal slip (3.77): a wheel's angular speed is
// its contact point's forward speed over r, and F_i = tau_i / r (3.92).
//
// State x = [X, Y, theta, X_d, Y_d, theta_d, i_L, i_R] (world-frame pose and
// its rate, armature currents); input u = side voltages [u_L, u_R] [V].
// A Plant (control/interface.hpp).
//
// Optional payload (plants/payload.hpp): from its time on, mass and yaw
// inertia are the payload's (a load put on board at once; the normal loads,
// hence the ground resistance, grow with the mass). Geometry, friction
// coefficients and drive stay those of the empty vehicle.
// Channels (plants/base_measurement.hpp): pose, body_velocity, current,
// wheel_speed (the measurement); voltage (the input) [V]; side_torque
// (3.70) [N m]; mass, yaw_inertia at t.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "mobman/base/electric_drive.hpp"
#include "mobman/base/wheel_friction.hpp"
#include "mobman/plants/base_measurement.hpp"
#include "mobman/plants/payload.hpp"

namespace mobman {

class FreeBodyPlant {
 public:
  using State = Eigen::Matrix<double, 8, 1>;
  using Input = Eigen::Vector2d;
  using Measurement = BaseMeasurement;
  static constexpr int kPositions = 3;  // x.head<3>() integrates x.segment<3>(3)

  explicit FreeBodyPlant(const BaseParams& p, const std::optional<Payload>& payload = std::nullopt)
      : p_(p), loaded_(p) {
    p_.validate();
    if (!payload) return;
    validate(*payload, "payload");
    payload_time_ = payload->time;
    loaded_.mass = payload->mass;
    loaded_.yaw_inertia = payload->yaw_inertia;
    loaded_.validate();
  }
  const BaseParams& params() const noexcept { return p_; }
  // The vehicle at time t (with the payload from payload_time on).
  const BaseParams& params_at(double t) const noexcept { return t >= payload_time_ ? loaded_ : p_; }

  static State state(const Eigen::Vector3d& pose, const Eigen::Vector3d& body_velocity = Eigen::Vector3d::Zero(),
                     const Eigen::Vector2d& current = Eigen::Vector2d::Zero()) noexcept {
    const double c = std::cos(pose(2)), s = std::sin(pose(2));
    State x;
    x << pose, c * body_velocity(0) - s * body_velocity(1), s * body_velocity(0) + c * body_velocity(1),
        body_velocity(2), current;
    return x;
  }

  Measurement measure(const State& x) const noexcept {
    Measurement m;
    m.pose = x.head<3>();
    const double c = std::cos(x(2)), s = std::sin(x(2));
    m.body_velocity << c * x(3) + s * x(4), -s * x(3) + c * x(4), x(5);  // (3.76) inverted
    m.current = x.tail<2>();
    m.wheel_speed = wheel_speeds(p_, m.body_velocity(0), m.body_velocity(2));
    return m;
  }

  // Mechanical part alone: q_dd for side torques tau = [tau_L, tau_R] (3.114).
  Eigen::Vector3d acceleration(const State& x, const Eigen::Vector2d& tau) const noexcept {
    return acceleration(x, tau, p_);
  }
  // The same with the inertial parameters (and normal loads) of `q`.
  Eigen::Vector3d acceleration(const State& x, const Eigen::Vector2d& tau, const BaseParams& q) const noexcept {
    const Measurement m = measure(x);
    const double c = std::cos(x(2)), s = std::sin(x(2));
    const GroundResistance g = ground_resistance(q, m.body_velocity(0), m.body_velocity(1), m.body_velocity(2));
    const double f_forward = (tau(0) + tau(1)) / p_.wheel_radius - g.longitudinal;                // body x
    const double f_lateral = -g.lateral;                                                          // body y
    const double moment = p_.half_track * (tau(1) - tau(0)) / p_.wheel_radius - g.moment;      // (3.111), (3.107)
    return {(c * f_forward - s * f_lateral) / q.mass, (s * f_forward + c * f_lateral) / q.mass,  // (3.105)-(3.106)
            moment / q.yaw_inertia};
  }

  State derivative(const State& x, const Input& u, double t) const noexcept {
    State dx;
    dx.head<3>() = x.segment<3>(3);
    dx.segment<3>(3) = acceleration(x, side_torques(p_, x.tail<2>()), params_at(t));
    const Measurement m = measure(x);
    dx.tail<2>() = current_rate(p_, u, x.tail<2>(), m.wheel_speed);
    return dx;
  }

  void channels(sim::Log& log) const { base_channels(log); }
  void record(sim::LogRow& row, const State& x, const Input& u, double t) const noexcept {
    record_base(row, measure(x), u, params_at(t));
  }

  // Stored energy: kinetic energy of the body (3.102) plus the magnetic
  // energy of the armatures (1/2)(2 L_a) i^2 per side [J] (of the vehicle
  // without payload).
  double energy(const State& x) const noexcept {
    return 0.5 * p_.mass * (x(3) * x(3) + x(4) * x(4)) + 0.5 * p_.yaw_inertia * x(5) * x(5) +
           p_.armature_inductance * x.tail<2>().squaredNorm();
  }

 private:
  BaseParams p_, loaded_;
  double payload_time_ = std::numeric_limits<double>::infinity();
};

}  // namespace mobman
