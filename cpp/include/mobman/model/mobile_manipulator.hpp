#pragma once
// MobileManipulator: an ArmModel mounted on the skid-steer base through a
// fixed mount transform, the seed's nonholonomic mobile manipulator (§3.4).
// Values live in python/mobman/data/lwa3_rmp400.toml (each with its source or
// stated assumption); this class only checks them. Frames and coordinates
// (docs/mobile-manipulator.md):
//   W  world: z up, the ground is z = 0.
//   B  base frame: origin on the ground below the base's centre of mass, x
//      forward, y left, z up (BaseParams' body frame, dropped to the ground).
//      Its pose in W is (3.132): B = Rz(beta) at (x, y, 0).
//   A  the arm's base frame, fixed in B by the mount pose.
//   q   = [x, y, beta, q_1 .. q_n]   (3.128)-(3.130), [m, m, rad, rad...]
//   eta = [v, omega, qd_1 .. qd_n]   (3.134)-(3.137), v the forward speed of
//         B's origin [m/s], omega the yaw rate [rad/s], qd_a [rad/s].
// The base moves as the skid-steer constraint (3.87) allows: its lateral body
// velocity is -x_ICR omega (BaseParams::x_icr), so q_b' = S(beta) [v, omega]
// with S the velocity map (3.91), which is G(q_b) of (3.135) at x_ICR = 0.
#include <string>

#include "mobman/model/arm_model.hpp"
#include "mobman/model/base_params.hpp"
#include "mobman/options.hpp"
#include "mobman/spatial/inertia.hpp"

namespace mobman {

// The base body beyond what the planar models need: the height of its
// centre of mass and its roll and pitch inertias (the whole-robot URDF, the
// coupled dynamics and the tip-over margin use them).
struct BaseBody {
  double com_height = kUnset;     // [m] of the centre of mass above the ground
  double roll_inertia = kUnset;   // [kg m^2] about the body x axis through the CoM
  double pitch_inertia = kUnset;  // [kg m^2] about the body y axis through the CoM
  static auto fields() {
    return std::make_tuple(
        options::option("com_height", &BaseBody::com_height, options::positive(), "[m] CoM above the ground"),
        options::option("roll_inertia", &BaseBody::roll_inertia, options::positive(),
                        "[kg m^2] about the body x axis through the CoM"),
        options::option("pitch_inertia", &BaseBody::pitch_inertia, options::positive(),
                        "[kg m^2] about the body y axis through the CoM"));
  }
};

// The whole robot's rate limits beyond the arm's joint limits (which are the
// ArmModel's: one home).
struct WholeBodyLimits {
  double base_speed = kUnset;     // |v| [m/s]
  double base_yaw_rate = kUnset;  // |omega| [rad/s]
  double wheel_speed = kUnset;    // |wheel angular speed| [rad/s]
  static auto fields() {
    return std::make_tuple(
        options::option("base_speed", &WholeBodyLimits::base_speed, options::positive(), "[m/s] |v|"),
        options::option("base_yaw_rate", &WholeBodyLimits::base_yaw_rate, options::positive(), "[rad/s] |omega|"),
        options::option("wheel_speed", &WholeBodyLimits::wheel_speed, options::positive(),
                        "[rad/s] |angular speed| of every wheel"));
  }
};

class MobileManipulator {
 public:
  // Validates every part (ModelError naming the field): the arm, the base,
  // the mount (a rotation matrix and a bounded origin), the limits, and the
  // name of the base link (not one of the arm's links).
  MobileManipulator(ArmModel arm, BaseParams base, BaseBody body, Pose mount, WholeBodyLimits limits,
                    std::string name = "mobile_manipulator", std::string base_link = "mobile_base");

  const std::string& name() const noexcept { return name_; }
  const std::string& base_link() const noexcept { return base_link_; }
  const ArmModel& arm() const noexcept { return arm_; }
  const BaseParams& base() const noexcept { return base_; }
  const BaseBody& body() const noexcept { return body_; }
  // The arm's base frame A in the base frame B.
  const Pose& mount() const noexcept { return mount_; }
  const WholeBodyLimits& limits() const noexcept { return limits_; }

  // The base body (mass, CoM at com_height above B's origin, principal
  // inertias roll, pitch, yaw) about B's origin in B's axes, as the dynamics
  // recursions use it (dynamics/whole_body_rnea.hpp).
  const BodyInertia& base_inertia() const noexcept { return base_inertia_; }
  // The same body as an Inertial in B (the whole-robot URDF's base link).
  Inertial base_body_inertial() const;
  // Gravitational acceleration (0, 0, -g) in B (and in the world) [m/s^2].
  Eigen::Vector3d gravity() const noexcept { return {0.0, 0.0, -base_.gravity}; }

  int arm_dof() const noexcept { return arm_.dof(); }
  int configuration_size() const noexcept { return arm_.dof() + 3; }  // q
  int input_size() const noexcept { return arm_.dof() + 2; }          // eta

 private:
  ArmModel arm_;
  BaseParams base_;
  BaseBody body_;
  Pose mount_;
  WholeBodyLimits limits_;
  std::string name_, base_link_;
  BodyInertia base_inertia_;
};

// The model with a rigid payload held at the flange: `payload` (mass, CoM and
// inertia about it in the flange frame) merged into the last link. Validates
// the payload (ModelError naming `where`: positive mass, an inertia that is
// positive definite and satisfies the triangle inequality, or zero for a
// point mass). Configuration time: it allocates.
MobileManipulator with_flange_payload(const MobileManipulator& model, const Inertial& payload,
                                      const std::string& where = "payload");

}  // namespace mobman
