#pragma once
// The parameters the seed's adaptive base controller estimates, of the
// whole robot as the base carries it (seed 3.15-3.22, §4.1: "m is changing
// ... I is changing"): the total mass (base, arm, and a payload held at the
// flange: model/mobile_manipulator.hpp's with_flange_payload), its centre of
// mass in B, and its yaw inertia I(q_a) about B's vertical axis (the
// reference point of the planar model) and about the vertical axis through
// the whole robot's CoM, with dI/dt along the joint rates qd_a (the d/dt of
// each link's inertia moving with the link, Pinocchio's Inertia::variation).
// These are the top-left 3 x 3 of the coupled mass matrix
// (dynamics/whole_body_mass_matrix.hpp) read as a body. noexcept,
// allocation-free; q_a and qd_a have dof entries.
#include <Eigen/Core>

#include "mobman/model/mobile_manipulator.hpp"

namespace mobman {

struct EffectiveBaseParameters {
  double mass = 0.0;                                   // m [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();       // the whole robot's CoM in B [m]
  double yaw_inertia = 0.0;                            // about B's vertical axis [kg m^2]
  double yaw_inertia_about_com = 0.0;                  // about the vertical axis through com [kg m^2]
  double yaw_inertia_rate = 0.0;                       // d(yaw_inertia)/dt along qd_a [kg m^2/s]
};

EffectiveBaseParameters effective_base_parameters(const MobileManipulator& model, const VectorRef& q_a,
                                                  const VectorRef& qd_a) noexcept;

}  // namespace mobman
