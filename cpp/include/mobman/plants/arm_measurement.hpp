#pragma once
// What the arm plant reports to its controller (plants/arm_plant.hpp's
// measure()): joint positions and rates, possibly noisy.
#include "mobman/fwd.hpp"

namespace mobman {

struct ArmMeasurement {
  Vector7d q = Vector7d::Zero();   // [rad]
  Vector7d qd = Vector7d::Zero();  // [rad/s]
};

}  // namespace mobman
