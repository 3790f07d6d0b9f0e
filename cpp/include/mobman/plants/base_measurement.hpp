#pragma once
// What a base plant reports to its controller (the plant's measure()): pose,
// body-frame velocity, armature currents and wheel speeds. Both base plants
// (free body and constrained) report the same struct, so one controller
// drives either.
#include <Eigen/Core>

namespace mobman {

struct BaseMeasurement {
  Eigen::Vector3d pose = Eigen::Vector3d::Zero();           // q = [X, Y, theta], world frame (3.74)
  Eigen::Vector3d body_velocity = Eigen::Vector3d::Zero();  // [v_x, v_y, omega], body frame (3.72)-(3.73)
  Eigen::Vector2d current = Eigen::Vector2d::Zero();        // armature current [left, right] [A]
  Eigen::Vector2d wheel_speed = Eigen::Vector2d::Zero();    // [w_L, w_R] [rad/s] (3.85)
};

}  // namespace mobman
