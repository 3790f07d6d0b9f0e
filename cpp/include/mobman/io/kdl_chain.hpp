#pragma once
// Bridge to Orocos KDL: the same chain as a KDL::Chain (joints as
// KDL::Joint::RotAxis at the joint origins, link inertias in the link frames,
// as kdl_parser builds it from URDF). Used by the tests as an oracle and
// available to users who want KDL's solvers on a mobman model.
#include <kdl/chain.hpp>

#include "mobman/model/arm_model.hpp"

namespace mobman {

KDL::Chain to_kdl_chain(const ArmModel& model);

}  // namespace mobman
