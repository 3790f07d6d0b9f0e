#pragma once
// A sample of an arm reference (references/joint_reference.hpp): desired
// joint positions and their analytic derivatives, and the flange position
// they realise.
#include "mobman/fwd.hpp"

namespace mobman {

struct ArmReferenceSample {
  Vector7d q = Vector7d::Zero();    // q_d [rad]
  Vector7d qd = Vector7d::Zero();   // qdot_d [rad/s]
  Vector7d qdd = Vector7d::Zero();  // qddot_d [rad/s^2]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // desired flange position, base frame [m] (logging)
};

}  // namespace mobman
