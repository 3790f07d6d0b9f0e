#include "mobman/io/mjcf.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <set>
#include <sstream>

#include "mobman/dynamics/environment.hpp"
#include "xml_text.hpp"

namespace mobman {
namespace {

using xml::esc;
using xml::num;
using xml::vec;

// name, with "_" appended until it is not taken.
std::string fresh(std::string name, const std::set<std::string>& taken) {
  while (taken.count(name)) name += "_";
  return name;
}

// The bodies' names as written: MuJoCo's world body is "world", so a link of
// that name would be a repeated name.
class BodyNames {
 public:
  explicit BodyNames(std::set<std::string> links) : links_(std::move(links)) {}
  std::string operator()(const std::string& link) const { return link == "world" ? fresh(link, links_) : link; }

 private:
  std::set<std::string> links_;
};

BodyNames body_names(const ArmModel& arm, const std::string& extra = "") {
  std::set<std::string> links{arm.base_link()};
  for (const Joint& j : arm.joints()) links.insert(j.link_name);
  if (!extra.empty()) links.insert(extra);
  return BodyNames(std::move(links));
}

// MJCF's quat is w first.
std::string quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return num(q.w() + 0.0) + " " + vec(q.vec());
}

std::string frame(const Pose& P) { return "pos=\"" + vec(P.p) + "\" quat=\"" + quat(P.R) + "\""; }

// In principal axes, diagonalized here (to the rounding of the inertia)
// rather than by MuJoCo's iterative fullinertia.
std::string inertial(const Inertial& in) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(in.inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);  // a rotation, for quat
  Eigen::Vector3d d = eig.eigenvalues();                     // ascending
  // MuJoCo refuses d(2) > d(0) + d(1) by any amount, validate_inertial allows
  // it by rounding (1e-12 relative): the sum is the same body to that rounding.
  d(2) = std::min(d(2), d(0) + d(1));
  return "<inertial pos=\"" + vec(in.com) + "\" quat=\"" + quat(axes) + "\" mass=\"" + num(in.mass) +
         "\" diaginertia=\"" + vec(d) + "\"/>";
}

std::string joint(const std::string& name, const char* type, const char* axis) {
  return "<joint name=\"" + esc(name) + "\" type=\"" + type + "\" axis=\"" + axis + "\" limited=\"false\"/>";
}

void write_header(std::ostream& out, const std::string& name, const Eigen::Vector3d& gravity) {
  out << "<mujoco model=\"" << esc(name) << "\">\n"
      << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" autolimits=\"true\"/>\n"
      << "  <option gravity=\"" << vec(gravity) << "\"/>\n  <worldbody>\n";
}

const char* const kFooter = "  </worldbody>\n</mujoco>\n";

// The arm's base link as a body placed by `base` in its parent (no joint),
// the links nested in it, the tip site in the last; all closed again.
void write_arm(std::ostream& out, const ArmModel& arm, const Pose& base, const BodyNames& names,
               const std::string& indent) {
  out << indent << "<body name=\"" << esc(names(arm.base_link())) << "\" " << frame(base) << ">\n";
  std::string in = indent;
  for (const Joint& j : arm.joints()) {
    in += "  ";
    out << in << "<body name=\"" << esc(names(j.link_name)) << "\" " << frame(j.placement) << ">\n"
        << in << "  " << joint(j.name, "hinge", "0 0 1") << "\n"
        << in << "  " << inertial(j.link) << "\n";
  }
  out << in << "  <site name=\"" << esc(arm.tip_link()) << "\" " << frame(arm.tip_placement()) << "/>\n";
  for (int k = arm.dof(); k >= 0; --k) out << indent << std::string(2 * static_cast<size_t>(k), ' ') << "</body>\n";
}

}  // namespace

std::string to_mjcf(const ArmModel& model) {
  std::ostringstream out;
  write_header(out, model.name(), kStandardGravity);
  write_arm(out, model, Pose{}, body_names(model), "    ");
  out << kFooter;
  return out.str();
}

std::string to_mjcf(const MobileManipulator& model) {
  const ArmModel& arm = model.arm();
  std::set<std::string> arm_joints;
  for (const Joint& j : arm.joints()) arm_joints.insert(j.name);
  const BodyNames names = body_names(arm, model.base_link());
  std::ostringstream out;
  write_header(out, model.name(), model.gravity());
  // The slides come before the hinge, so that they move along the world's axes.
  out << "    <body name=\"" << esc(names(model.base_link())) << "\" pos=\"0 0 0\">\n"
      << "      " << joint(fresh("base_x", arm_joints), "slide", "1 0 0") << "\n"
      << "      " << joint(fresh("base_y", arm_joints), "slide", "0 1 0") << "\n"
      << "      " << joint(fresh("base_yaw", arm_joints), "hinge", "0 0 1") << "\n"
      << "      " << inertial(model.base_body_inertial()) << "\n";
  write_arm(out, arm, model.mount(), names, "      ");
  out << "    </body>\n" << kFooter;
  return out.str();
}

}  // namespace mobman
