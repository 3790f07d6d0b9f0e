#pragma once
// ArmModel: the constant description of a serial chain of revolute joints
// (geometry, inertial parameters, limits). Built and validated once at
// configuration time; every kernel takes it by const reference.
//
// Convention. Joint i (1-based) rotates link i relative to link i-1 (link 0 is
// the base) about the z axis of its joint frame. With P_i the constant
// placement of joint i+1's frame in link i (P_0 in the base, P_n = tip),
//   T_tip(q) = P_0 Rz(q_1) P_1 Rz(q_2) ... Rz(q_n) P_n.
// Link i's body frame is P_0 Rz(q_1) ... P_{i-1} Rz(q_i); its centre of mass
// and inertia tensor are expressed in it. For a standard DH table,
// P_0 = I and P_i = Tz(d_i) Tx(a_i) Rx(alpha_i): joint frame i+1 is DH frame i.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "mobman/fwd.hpp"
#include "mobman/model/model_error.hpp"
#include "mobman/spatial/inertia.hpp"
#include "mobman/spatial/pose.hpp"

namespace mobman {

struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();   // [rad]
  double upper = std::numeric_limits<double>::infinity();    // [rad]
  double velocity = std::numeric_limits<double>::infinity(); // [rad/s]
  double acceleration = std::numeric_limits<double>::infinity(); // [rad/s^2]
  double torque_nominal = std::numeric_limits<double>::infinity(); // continuous [N m]
  double torque_peak = std::numeric_limits<double>::infinity();    // peak [N m]
};

// Joint friction, seed (3.57): per joint k,
//   F_k(qd) = viscous*qd + sgn(qd) * [coulomb + (static_friction - coulomb) * exp(-|qd|/stribeck_velocity)],
// with sgn replaced by tanh(qd/smoothing_velocity) in the smooth model used
// for simulation (sgn is discontinuous at rest). stribeck_velocity = 0 means
// no Stribeck term (the friction is coulomb for every qd != 0). The seed gives
// no values: the data files document the assumed ones. All finite and >= 0;
// smoothing_velocity > 0. URDF's <dynamics damping friction> carries viscous
// and coulomb only (io/urdf.hpp).
struct JointFriction {
  double viscous = 0.0;             // b_v [N m s/rad]
  double coulomb = 0.0;             // b_d, dynamic (Coulomb) friction [N m]
  double static_friction = 0.0;     // b_s, friction at rest (break-away) [N m]
  double stribeck_velocity = 0.0;   // epsilon [rad/s]
  double smoothing_velocity = 1e-3; // delta of the smooth model tanh(qd/delta) [rad/s]
};

struct Joint {
  std::string name;
  std::string link_name;  // the link this joint moves
  Pose placement;         // P_{i-1}: this joint's frame in the previous link's frame
  JointLimits limits;
  Inertial link;          // inertial parameters of the link this joint moves
  JointFriction friction;
};

// What a model taken out of a larger description (io/urdf.hpp) took from
// beyond its chain; empty for a model built from a DH table.
struct ChainExtraction {
  struct MergedLink {
    std::string link;  // a link of the description that is no joint's link
    std::string body;  // the link of the moving body it is rigidly part of
  };
  struct LockedJoint {
    std::string name;
    double position;  // [rad] or [m] (prismatic)
  };
  std::string root_link;                  // the description's root ("": the base itself)
  Pose base_in_root;                      // base frame in the root frame, joints above the base locked
  std::vector<MergedLink> merged_links;   // chain order, then depth first
  std::vector<LockedJoint> locked_joints; // above the base (root first), then off the chain
};

// One row of a standard DH table (Tz(d) Tx(a) Rx(alpha) after Rz(theta + offset)).
struct DHRow {
  double d = 0.0, a = 0.0, alpha = 0.0, theta_offset = 0.0;
};

class ArmModel {
 public:
  // Validates every field (names unique and validate_name, numbers within
  // model_domain.hpp); throws ModelError naming the first bad one.
  ArmModel(std::string name, std::string base_link, std::string tip_link, std::vector<Joint> joints,
           Pose tip_placement, ChainExtraction extraction = {});

  // Standard DH chain: joints[i].placement is overwritten from dh[i-1]
  // (P_0 = I), the tip placement is the last row's offset. The table is kept
  // so that it can be reported (mobman info).
  static ArmModel from_dh(std::string name, const std::vector<DHRow>& dh, std::vector<Joint> joints,
                          std::string base_link = "base_link", std::string tip_link = "flange");

  int dof() const noexcept { return static_cast<int>(joints_.size()); }
  const std::string& name() const noexcept { return name_; }
  const std::string& base_link() const noexcept { return base_link_; }
  const std::string& tip_link() const noexcept { return tip_link_; }
  const std::vector<Joint>& joints() const noexcept { return joints_; }
  const Joint& joint(int i) const noexcept { return joints_[static_cast<size_t>(i)]; }
  const Pose& tip_placement() const noexcept { return tip_; }
  // body_inertia(joint(i).link), computed at construction.
  const BodyInertia& link_inertia(int i) const noexcept { return link_inertia_[static_cast<size_t>(i)]; }
  const std::optional<std::vector<DHRow>>& dh() const noexcept { return dh_; }
  const ChainExtraction& extraction() const noexcept { return extraction_; }

  double total_mass() const noexcept { return total_mass_; }
  // True when every placement (joints and tip) has the form Trans(p) Rx(alpha),
  // i.e. its rotation has e_x as first row and column exactly, as DH placements
  // do: the kinematics kernels then skip the products by those zeros and ones.
  bool placements_rotate_about_x() const noexcept { return placements_rotate_about_x_; }
  // Sum of the distances between consecutive joint origins and the tip: the
  // base-to-tip distance when the chain is stretched along a line.
  double stretched_reach() const noexcept;

  VectorJ lower_limits() const;
  VectorJ upper_limits() const;
  VectorJ velocity_limits() const;
  VectorJ acceleration_limits() const;
  VectorJ torque_limits() const;          // peak
  VectorJ nominal_torque_limits() const;  // continuous

 private:
  void validate() const;

  std::string name_, base_link_, tip_link_;
  std::vector<Joint> joints_;
  std::vector<BodyInertia> link_inertia_;
  Pose tip_;
  std::optional<std::vector<DHRow>> dh_;
  ChainExtraction extraction_;
  double total_mass_ = 0.0;
  bool placements_rotate_about_x_ = false;
};

// Physical validity of a rigid body's inertial parameters: finite, m > 0,
// inertia symmetric positive definite satisfying the triangle inequalities
// (I_xx + I_yy >= I_zz and permutations, on the principal moments), and
// within the model's domain (model_domain.hpp: mass, principal moments, com).
// Throws ModelError naming `field`.
void validate_inertial(const Inertial& in, const std::string& field);

// A part of a rigid body (a URDF link merged into a moving body): as
// validate_inertial, or a point mass (zero inertia: mass and com as there),
// or nothing (zero mass and inertia: a frame). The sum is validated as a body.
void validate_inertial_part(const Inertial& in, const std::string& field);

// Names of the model, its links and joints (URDF identifiers): non-empty
// UTF-8 without control characters (so that every name can be written to
// and read back from URDF). Throws ModelError naming `field`.
void validate_name(const std::string& name, const std::string& field);

// Length of the longest prefix of `s` that is well-formed UTF-8.
size_t utf8_valid_prefix(std::string_view s) noexcept;

// Throws ModelError naming `field` and the offset of the first byte of `s`
// that is not well-formed UTF-8 (overlong forms and surrogates included).
void require_utf8(std::string_view s, const std::string& field);

// Each coordinate within +-model_domain::kLength; throws ModelError naming
// `field`, the coordinate and the bound.
void validate_position(const Eigen::Vector3d& p, const std::string& field);
// ModelError naming `field` unless P is finite, its origin within
// validate_position's bound and its rotation a proper rotation matrix (1e-9).
void validate_pose(const Pose& P, const std::string& field);

// Inertial of a solid cylinder of the given mass, diameter and length whose
// axis is the local z axis, centred at `com`.
Inertial solid_cylinder(double mass, double diameter, double length, const Eigen::Vector3d& com);

// Sum of two bodies expressed in the same frame (parallel-axis theorem).
Inertial combine(const Inertial& a, const Inertial& b);

// The same body seen from a frame in which the body's frame has pose X.
Inertial transform(const Inertial& in, const Pose& X);

}  // namespace mobman
