#pragma once
// A configuration given by the user (an IK start, an initial state, a pose to
// draw) checked against the arm's joint position limits at configuration time.
#include <string>

#include "mobman/model/arm_model.hpp"

namespace mobman {

// ModelError "key: joint i (name) at q rad is outside its limits [lower, upper]"
// unless q has dof() entries, each within its joint's limits.
void require_within_limits(const ArmModel& arm, const Eigen::Ref<const Eigen::VectorXd>& q, const std::string& key);

}  // namespace mobman
