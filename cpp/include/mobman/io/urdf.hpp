#pragma once
// URDF in and out (configuration time; throws ModelError with a clear message).
//
// Loading takes the serial chain from base_link to tip_link: revolute and
// continuous joints become model joints (continuous: no position limits),
// fixed joints are folded into the placements. Each moving body is the link
// its joint moves and everything rigidly attached to it off the chain: links
// below it through fixed joints, and through movable joints (revolute,
// continuous, prismatic: fingers, grippers, a sensor on a pan joint), which
// are locked at UrdfOptions::locked (default 0) and merged rigidly. Below the
// tip this is the tool, hand and fingers: part of the last body by default
// (include_below_tip), the tip frame staying the link the caller named. The
// model records what it merged and locked (ArmModel::extraction()). Joint
// axes are rotated onto the local z axis of the joint frame, so link
// inertials are re-expressed in that frame.
//
// A base that is not the URDF's root (an arm on a torso): the joints above it
// are locked in the same way, and ChainExtraction::base_in_root is the base's
// pose in the root frame; gravity stays an argument in the base frame (the
// kernels' default is -z of the base), and root_gravity(model)
// (dynamics/environment.hpp) is standard gravity along the root's -z in it.
//
// Locking: a mimic joint follows its master (multiplier * q + offset; its own
// name may not be given); every locked position, given or 0, must be finite,
// within the model's domain and within the joint's limits (revolute,
// prismatic), else ModelError names the joint. A name in `locked` that is not
// a joint this load locks is refused (naming it). Refused: prismatic,
// floating, planar and mimic joints on the path; floating and planar joints
// where a joint would be locked (one number cannot place them), and mimic
// joints whose master is on the chain or itself a mimic; unknown links; a tip
// that is not below the base (naming both and the path up from the tip); a
// moving body without an <inertial>; malformed XML.
//
// A document for which urdfdom reports an error is refused with its message,
// even where urdfdom goes on with a default (a mass it cannot read).
//
// Hostile text is refused before it can hang or crash the parser: bytes that
// are not UTF-8 and NUL (with their offset), tags that cannot be delimited,
// elements nested deeper than 100; after parsing, a link that is the child of
// two joints and cycles of joints (naming a joint and a link). Every
// <inertial> that is loaded or merged is validated as a part of its body
// (validate_inertial_part: real files carry point masses and massless frames)
// and every <origin> bounded (model/model_domain.hpp), naming the URDF
// element; each body's sum is validated by ArmModel.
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
#include <map>
#include <string>

#include "mobman/model/arm_model.hpp"
#include "mobman/model/mobile_manipulator.hpp"

namespace mobman {

struct UrdfOptions {
  // Positions [rad; m for prismatic] of joints that are locked (off the chain
  // or above the base); a joint not named is locked at 0.
  std::map<std::string, double> locked;
  // What hangs below tip_link is part of the last moving body: on by default
  // because it is the real robot's mass; off for a tool modelled as a payload.
  bool include_below_tip = true;
};

ArmModel load_urdf_file(const std::string& path, const std::string& base_link, const std::string& tip_link,
                        const UrdfOptions& options = {});
ArmModel load_urdf_string(const std::string& xml, const std::string& base_link, const std::string& tip_link,
                          const UrdfOptions& options = {});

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
