#pragma once
// What a base plant reports to its controller (the plant's measure()): pose,
// body-frame velocity, armature currents and wheel speeds. Both base plants
// (free body and constrained) report the same struct, so one controller
// drives either; they also log the same channels (base_channels).
#include <Eigen/Core>

#include "mobman/base/electric_drive.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

struct BaseMeasurement {
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();           // q = [X, Y, theta], world frame (3.74)
  Eigen::Vector3d body_velocity = Eigen::Vector3d::Zero();  // [v_x, v_y, omega], body frame (3.72)-(3.73)
  Eigen::Vector2d current = Eigen::Vector2d::Zero();        // armature current [left, right] [A]
  Eigen::Vector2d wheel_speed = Eigen::Vector2d::Zero();    // [w_L, w_R] [rad/s] (3.85)
};

// The channels of a base plant: the measurement (pose, body_velocity,
// current, wheel_speed), the input (voltage [V]), the side torques of the
// currents (3.70) [N m] and the vehicle's mass [kg] and yaw_inertia [kg m^2].
inline void base_channels(sim::Log& log) {
  log.add({{"pose", 3}, {"body_velocity", 3}, {"current", 2}, {"wheel_speed", 2}});
  log.add({{"voltage", 2}, {"side_torque", 2}, {"mass", 1}, {"yaw_inertia", 1}});
}
inline void record_base(sim::LogRow& row, const BaseMeasurement& y, const Eigen::Vector2d& voltage,
                        const BaseParams& p) noexcept {
  row.put(y.pose, y.body_velocity, y.current, y.wheel_speed);
  row.put(voltage, side_torques(p, y.current), p.mass, p.yaw_inertia);
}

}  // namespace mobman
