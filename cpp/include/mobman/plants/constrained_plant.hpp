#pragma once
// The skid-steer base on its constrained model (3.121, base/reduced_dynamics.hpp)
// as a plant: a cheaper alternative to the free-body friction plant
// (plants/free_body_plant.hpp) that obeys (3.87) exactly.
#include <Eigen/Core>

#include "mobman/base/electric_drive.hpp"
#include "mobman/base/reduced_dynamics.hpp"
#include "mobman/plants/base_measurement.hpp"

namespace mobman {

// Plant on the constrained model: state x = [X, Y, theta, v_x, omega, i_L, i_R],
// q_d = S(q) eta (3.89), eta_d from (3.121), currents from (3.71); input:
// side voltages [V]. A Plant (control/interface.hpp); its channels are the
// free-body plant's (plants/base_measurement.hpp).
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

  void channels(sim::Log& log) const { base_channels(log); }
  void record(sim::LogRow& row, const State& x, const Input& u, double /*t*/) const noexcept {
    record_base(row, measure(x), u, p_);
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
