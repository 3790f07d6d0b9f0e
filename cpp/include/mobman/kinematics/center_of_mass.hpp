#pragma once
// Whole-arm centre of mass (seed 3.15-3.22): the mass-weighted mean of every
// link's centre of mass, in the base frame. Hot path: no allocation, noexcept.
#include "mobman/kinematics/forward_kinematics.hpp"

namespace mobman {

Eigen::Vector3d center_of_mass(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q) noexcept;

}  // namespace mobman
