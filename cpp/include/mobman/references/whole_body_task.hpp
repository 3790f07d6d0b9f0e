#pragma once
// End-effector tasks of the mobile manipulator in the world frame (z up,
// ground z = 0; docs/mobile-manipulator.md), with analytic twists:
//   helix   the CartesianPath of references/cartesian_path.hpp read in the
//           world (the seed's (3.59) and its scaled versions), at a constant
//           orientation;
//   corner  a path around a corner at constant speed: a straight line, a
//           circular arc turning by turn_angle (+ left), another straight
//           line; the gripper turns about z with the path's tangent (its
//           orientation is Rz(psi - heading) R_0), so that the base must turn.
//           After the end the task holds still.
#include "mobman/options.hpp"
#include "mobman/references/cartesian_path.hpp"
#include "mobman/spatial/pose.hpp"

namespace mobman {

namespace sim {
class Log;
class LogRow;
}  // namespace sim

struct WholeBodyTaskSample {
  Pose pose;                        // desired end-effector pose in the world
  Vector6d twist = Vector6d::Zero();  // its twist [v; w], world frame
};

struct CornerPathOptions {
  Eigen::Vector3d start = Eigen::Vector3d::Constant(kUnset);  // [m] world
  double heading = kUnset;          // [rad] direction of the first line about z
  double speed = kUnset;            // [m/s]
  double straight_length = kUnset;  // [m] of each line
  double radius = kUnset;           // [m] of the arc
  double turn_angle = kUnset;       // [rad] + left
  Eigen::Vector3d orientation_rpy = Eigen::Vector3d::Constant(kUnset);  // R_0 at the start
  static auto fields() {
    using S = CornerPathOptions;
    using namespace options;
    return std::make_tuple(
        option("start", &S::start, position_domain(), "start of the path, world [m]"),
        option("heading", &S::heading, finite(), "direction of the first line about z [rad]"),
        option("speed", &S::speed, positive(), "speed along the path [m/s]"),
        option("straight_length", &S::straight_length, non_negative(), "length of each line [m]"),
        option("radius", &S::radius, positive(), "radius of the arc [m]"),
        option("turn_angle", &S::turn_angle, one_turn_domain(), "turn of the arc, + left [rad]"),
        option("orientation_rpy", &S::orientation_rpy, one_turn_domain(),
               "gripper orientation at the start, Rz(yaw) Ry(pitch) Rx(roll) [rad]"));
  }
  double length() const noexcept;  // of the whole path [m]
};

enum class WholeBodyTaskKind { kHelix, kCorner };

struct WholeBodyTaskOptions {
  WholeBodyTaskKind kind = WholeBodyTaskKind::kHelix;
  CartesianPathOptions helix;
  CornerPathOptions corner;
  static auto fields() {
    using S = WholeBodyTaskOptions;
    using namespace options;
    return std::make_tuple(option("kind", &S::kind, "the task: helix or corner"),
                           option("helix", &S::helix, "a helix (3.59) in the world"),
                           option("corner", &S::corner, "a path around a corner"));
  }
};

class WholeBodyTask {
 public:
  using Sample = WholeBodyTaskSample;
  // Validates the options of the chosen kind (ModelError naming where.<key>).
  explicit WholeBodyTask(const WholeBodyTaskOptions& options, const std::string& where = "task");
  Sample sample(double t) const noexcept;

  void channels(sim::Log& log) const;  // desired_position (3), desired_rpy (3)
  void record(sim::LogRow& row, const Sample& r) const noexcept;

 private:
  Sample corner(double t) const noexcept;
  WholeBodyTaskOptions options_;
  CartesianPath helix_;
  Eigen::Matrix3d corner_orientation_ = Eigen::Matrix3d::Identity();
};

}  // namespace mobman

namespace mobman::options {
template <>
struct EnumNames<WholeBodyTaskKind> {
  static constexpr std::pair<WholeBodyTaskKind, const char*> values[] = {{WholeBodyTaskKind::kHelix, "helix"},
                                                                         {WholeBodyTaskKind::kCorner, "corner"}};
};
}  // namespace mobman::options
