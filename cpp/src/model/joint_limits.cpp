#include "mobman/model/joint_limits.hpp"

#include <cmath>

namespace mobman {

void require_within_limits(const ArmModel& arm, const Eigen::Ref<const Eigen::VectorXd>& q, const std::string& key) {
  if (q.size() != arm.dof())
    throw ModelError(key + ": must have " + std::to_string(arm.dof()) + " entries, got " + std::to_string(q.size()));
  for (int i = 0; i < arm.dof(); ++i) {
    const JointLimits& l = arm.joint(i).limits;
    if (std::isfinite(q(i)) && q(i) >= l.lower && q(i) <= l.upper) continue;
    throw ModelError(key + ": joint " + std::to_string(i + 1) + " (" + arm.joint(i).name + ") at " +
                     format_value(q(i)) + " rad is outside its limits [" + format_value(l.lower) + ", " +
                     format_value(l.upper) + "]");
  }
}

}  // namespace mobman
