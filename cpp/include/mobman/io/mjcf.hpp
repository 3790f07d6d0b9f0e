#pragma once
// MJCF out (MuJoCo's XML model format): the rigid-body model alone, for a
// second, independent simulator to cross-check the dynamics against
// (tests/python/test_mujoco.py; docs/mobile-manipulator.md, "Coupled dynamics").
//
// One nested <body> per link, placed as in ArmModel (pos + quat of the joint
// placement, the transform before Rz(q)), with a hinge about its local z at
// its origin; the tip frame is a <site> in the last body. Each body's
// <inertial> is the link's, about its CoM, in principal axes (pos, quat,
// diaginertia). Doubles with 17 significant digits. What the rigid-body
// equations do not contain is left out: no geoms (so no contacts), no joint
// limits, damping, armature or friction loss, no actuators (apply joint
// torques as qfrc_applied). The compiler takes the inertials as written
// (inertiafromgeom="false").
//
// Nothing a valid model holds is refused: every moving body has a mass >= 1e-6
// kg and principal moments >= 1e-12 kg m^2 (ArmModel's domain), above MuJoCo's
// minimum (1e-15). Two adjustments keep MuJoCo from refusing a valid model:
// a largest principal moment above the sum of the other two by rounding
// (validate_inertial's slack of 1e-12 relative; MuJoCo allows none) is written
// as that sum, and a body named "world" (MuJoCo's name for the world body) is
// written as "world_" (lengthened until no other body has the name).
#include <string>

#include "mobman/model/arm_model.hpp"
#include "mobman/model/mobile_manipulator.hpp"

namespace mobman {

// The arm on a fixed base: its base link is a body welded to the world (no
// joint), gravity standard (dynamics/environment.hpp: kStandardGravity, the
// kernels' default). MuJoCo's qpos, qvel are q, qd.
std::string to_mjcf(const ArmModel& model);

// The whole robot: the base body (MobileManipulator::base_body_inertial(), in
// B) on three joints, slide x and slide y along the world axes then hinge z
// (named base_x, base_y, base_yaw, each lengthened with "_" until no arm joint
// has its name), the arm's base link fixed in it at the mount pose, then the
// arm as above; gravity the base's (BaseParams::gravity). No wheels and no
// ground. MuJoCo's qpos is q = [x, y, beta, q_a], but its qvel is
// [x', y', beta', qd_a], the world-frame rates: mobman's nu has the base's
// body-frame velocity [v_x, v_y] = R(beta)^T [x', y'] in their place.
std::string to_mjcf(const MobileManipulator& model);

}  // namespace mobman
