#pragma once
// URDF in and out (configuration time; throws ModelError with a clear message).
//
// Loading takes the serial chain from base_link to tip_link: revolute and
// continuous joints become model joints (continuous: no position limits),
// fixed joints are folded into the placements, and the inertials of links
// rigidly attached to a moving body (also through fixed side branches) are
// merged into it. Joint axes are rotated onto the local z axis of the joint
// frame, so link inertials are re-expressed in that frame. Refused: prismatic,
// floating, planar and mimic joints on the path, side branches that contain a
// moving joint, unknown links, a tip that is not below the base, a moving body
// without an <inertial>, and malformed XML. What hangs below tip_link is not
// part of the model.
//
// Hostile text is refused before it can hang or crash the parser: bytes that
// are not UTF-8 and NUL (with their offset), tags that cannot be delimited,
// elements nested deeper than 100; after parsing, a link that is the child of
// two joints and cycles of joints (naming a joint and a link). Every
// <inertial> that is loaded or merged is validated (validate_inertial) and
// every <origin> bounded (model/model_domain.hpp), naming the URDF element.
// load_urdf_file refuses directories and unreadable paths naming the path,
// and prefixes every other error with it.
//
// URDF carries one effort limit (used as both peak and nominal torque) and no
// acceleration limit (+inf); a velocity or effort of 0 (urdfdom's value when
// the attribute is absent) means "unknown" (+inf). Joint friction: URDF's
// <dynamics damping friction> is the viscous and the Coulomb coefficient
// (JointFriction::viscous, ::coulomb); URDF carries no static friction and no
// Stribeck velocity, so loading sets static_friction = coulomb (no Stribeck
// peak) and writing drops them: only viscous and Coulomb friction round-trip.
#include <string>

#include "mobman/model/arm_model.hpp"
#include "mobman/model/mobile_manipulator.hpp"

namespace mobman {

ArmModel load_urdf_file(const std::string& path, const std::string& base_link, const std::string& tip_link);
ArmModel load_urdf_string(const std::string& xml, const std::string& base_link, const std::string& tip_link);

// URDF text of the model: one link per body (frames as in ArmModel, axes z),
// doubles written with 17 significant digits so that loading gives the model
// back; names escaped for XML. A tip that is the last joint's link is written
// as that link's frame (the last joint's axis and inertial expressed in it).
std::string to_urdf(const ArmModel& model);

// URDF text of the whole robot: the base link (the base frame B, at ground
// level, with the base's mass, centre of mass and inertias), a fixed joint
// "mount_joint" to the arm's base link at the mount pose, then the arm as
// above. The planar motion of B in the world is not a URDF joint: load it
// with a planar root joint (Pinocchio: JointModelPlanar; its configuration
// [x, y, cos beta, sin beta, q_a] and velocity [v, v_y, omega] in B).
std::string to_urdf(const MobileManipulator& model);

}  // namespace mobman
