#pragma once
// Joint-space gains of the arm's torque controllers (computed torque, PD +
// gravity: control/arm/), which follow the Controller concept of
// control/interface.hpp for the 7-joint arm:
//   Vector7d step(const ArmMeasurement& y, const ArmReferenceSample& r, double t) noexcept;
// y: measured joint positions and rates (plants/arm_measurement.hpp); r:
// desired joint positions, rates and accelerations (analytic,
// references/arm_reference_sample.hpp); returns the demanded joint torques
// [N m] (the plant saturates them at its peak torques).
#include <Eigen/Core>
#include <string>

#include "mobman/model/arm_model.hpp"
#include "mobman/plants/arm_measurement.hpp"
#include "mobman/references/arm_reference_sample.hpp"

namespace mobman {

// Per-joint PD gains of the error dynamics e'' + K_D e' + K_P e = 0 (e = q_d - q):
// K_P = w^2, K_D = 2 zeta w, from a natural frequency w [rad/s] and a damping
// ratio zeta per joint. Throws ModelError naming `where`.natural_frequency /
// .damping when a value is not finite or not > 0.
struct JointGains {
  Vector7d kp = Vector7d::Zero();  // [1/s^2]
  Vector7d kd = Vector7d::Zero();  // [1/s]
  static JointGains from_frequency(const Vector7d& natural_frequency, const Vector7d& damping,
                                   const char* where = "controller");
  // ModelError naming where.kp / where.kd unless every entry is finite and
  // > 0 (what from_frequency gives): the controllers' check of gains set directly.
  void check(const std::string& where) const;
};

// Throws ModelError unless `model` has exactly 7 joints (the arm controllers
// and plant are fixed-size).
void require_seven_joints(const ArmModel& model, const char* who);

}  // namespace mobman
