#pragma once
// The common interface of the arm's joint-torque controllers (computed torque,
// PD + gravity; the MRAC and mobile-manipulator issues reuse it): the
// Controller concept of sim/loop.hpp specialised to a 7-joint arm,
//
//   Vector7d step(const ArmMeasurement& y, const ArmReferenceSample& r, double t) noexcept;
//
// y: measured joint positions and rates; r: desired joint positions, rates and
// accelerations (analytic, sim/joint_reference.hpp); returns the demanded
// joint torques [N m] (the plant saturates them at its peak torques). A
// controller is built (and allocates) at configuration time; step is
// real-time safe: noexcept, no allocation, no I/O. It may keep state.
#include <Eigen/Core>

#include "mobman/model/arm_model.hpp"

namespace mobman {

using Vector7d = Eigen::Matrix<double, 7, 1>;

struct ArmMeasurement {
  Vector7d q = Vector7d::Zero();   // [rad]
  Vector7d qd = Vector7d::Zero();  // [rad/s]
};

struct ArmReferenceSample {
  Vector7d q = Vector7d::Zero();    // q_d [rad]
  Vector7d qd = Vector7d::Zero();   // qdot_d [rad/s]
  Vector7d qdd = Vector7d::Zero();  // qddot_d [rad/s^2]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // desired flange position, base frame [m] (logging)
};

// Per-joint PD gains of the error dynamics e'' + K_D e' + K_P e = 0 (e = q_d - q):
// K_P = w^2, K_D = 2 zeta w, from a natural frequency w [rad/s] and a damping
// ratio zeta per joint. Throws ModelError naming `where`.natural_frequency /
// .damping when a value is not finite or not > 0.
struct JointGains {
  Vector7d kp = Vector7d::Zero();  // [1/s^2]
  Vector7d kd = Vector7d::Zero();  // [1/s]
  static JointGains from_frequency(const Vector7d& natural_frequency, const Vector7d& damping,
                                   const char* where = "controller");
};

// Throws ModelError unless `model` has exactly 7 joints (the arm controllers
// and plant are fixed-size).
void require_seven_joints(const ArmModel& model, const char* who);

}  // namespace mobman
