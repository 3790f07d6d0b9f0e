#pragma once
// What the arm's dynamics depend on besides its own state: gravity and the
// motion of the base it is mounted on (the arm rides on the mobile base).
// Every dynamics kernel takes an Environment; the default is a fixed base
// under standard gravity along -z of the base frame.
#include <Eigen/Core>

namespace mobman {

// Motion of the arm's base frame relative to an inertial frame, in base-frame
// coordinates. Velocities: the base's twist (angular velocity, and velocity
// of the base-frame origin). Accelerations: the time derivatives of those
// base-frame coordinates (the spatial acceleration, as Pinocchio's free-flyer
// `a`): angular_acceleration = d(omega)/dt and linear_acceleration = a_o -
// omega x v_o, where a_o is the classical acceleration of the base origin.
// For a base that does not rotate (omega = 0) both are the classical ones.
struct BaseMotion {
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();       // [m/s]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();      // [rad/s]
  Eigen::Vector3d linear_acceleration = Eigen::Vector3d::Zero();   // [m/s^2]
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  // [rad/s^2]
};

inline const Eigen::Vector3d kStandardGravity(0.0, 0.0, -9.81);  // [m/s^2], base frame

class ArmModel;

// Standard gravity along -z of the description's root frame, in the model's
// base frame (ChainExtraction::base_in_root): kStandardGravity for a base that
// is the root or aligned with it (every DH model). Pass it as gravity for an
// arm whose base is not (an arm on a torso, io/urdf.hpp).
Eigen::Vector3d root_gravity(const ArmModel& model);

struct Environment {
  Eigen::Vector3d gravity = kStandardGravity;  // gravitational acceleration in the base frame [m/s^2]
  BaseMotion base;
};

}  // namespace mobman
