#include "mobman/io/urdf.hpp"

#include <console_bridge/console.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

namespace mobman {
namespace {

// Collects urdfdom's error messages so they can be put in the exception.
class ErrorCollector : public console_bridge::OutputHandler {
 public:
  ErrorCollector() { console_bridge::useOutputHandler(this); }
  ~ErrorCollector() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages_ += (messages_.empty() ? "" : "; ") + text;
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

Pose to_pose(const urdf::Pose& u) {
  Pose P;
  const Eigen::Quaterniond qt(u.rotation.w, u.rotation.x, u.rotation.y, u.rotation.z);
  P.R = qt.normalized().toRotationMatrix();
  P.p << u.position.x, u.position.y, u.position.z;
  return P;
}

Inertial to_inertial(const urdf::Inertial& u) {
  Inertial in;
  const Pose O = to_pose(u.origin);
  in.mass = u.mass;
  in.com = O.p;
  Eigen::Matrix3d I;
  I << u.ixx, u.ixy, u.ixz, u.ixy, u.iyy, u.iyz, u.ixz, u.iyz, u.izz;
  in.inertia = O.R * I * O.R.transpose();
  return in;
}

// Rotation taking the z axis onto the unit vector a (the joint axis).
Eigen::Matrix3d z_onto(const Eigen::Vector3d& a) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), a).toRotationMatrix();
}

bool is_moving(int type) {
  return type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS;
}

std::string type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

// Adds to `body` the inertials of `link` (pose X in the body frame) and of
// everything attached to it by fixed joints, except the child `skip`.
void merge_rigid_subtree(const urdf::Link& link, const Pose& X, const std::string& skip, Inertial& body) {
  if (link.inertial && link.inertial->mass > 0.0) body = combine(body, transform(to_inertial(*link.inertial), X));
  for (const auto& j : link.child_joints) {
    if (j->child_link_name == skip) continue;
    if (j->type != urdf::Joint::FIXED)
      throw ModelError("urdf: link '" + link.name + "' has a side branch through " + type_name(j->type) +
                       " joint '" + j->name + "': a serial chain from base_link to tip_link is required");
    for (const auto& c : link.child_links)
      if (c->name == j->child_link_name)
        merge_rigid_subtree(*c, X * to_pose(j->parent_to_joint_origin_transform), "", body);
  }
}

JointLimits to_limits(const urdf::Joint& j) {
  JointLimits L;
  const auto unknown_if_zero = [](double v) { return v == 0.0 ? std::numeric_limits<double>::infinity() : v; };
  if (j.limits) {
    if (j.type == urdf::Joint::REVOLUTE) {
      L.lower = j.limits->lower;
      L.upper = j.limits->upper;
    }
    L.velocity = unknown_if_zero(j.limits->velocity);
    L.torque_peak = unknown_if_zero(j.limits->effort);
    L.torque_nominal = L.torque_peak;
  }
  return L;
}

// URDF <dynamics damping friction>: viscous [N m s/rad] and Coulomb [N m]
// friction. URDF has no static friction or Stribeck velocity: the friction at
// rest is taken equal to the Coulomb friction (no Stribeck peak).
JointFriction to_friction(const urdf::Joint& j) {
  JointFriction F;
  if (j.dynamics) {
    F.viscous = j.dynamics->damping;
    F.coulomb = j.dynamics->friction;
    F.static_friction = F.coulomb;
  }
  return F;
}

ArmModel build(const urdf::ModelInterface& m, const std::string& base_link, const std::string& tip_link) {
  auto base = m.getLink(base_link);
  auto tip = m.getLink(tip_link);
  std::string names;
  for (const auto& [name, _] : m.links_) names += (names.empty() ? "" : ", ") + name;
  if (!base) throw ModelError("base_link: unknown link '" + base_link + "' (links: " + names + ")");
  if (!tip) throw ModelError("tip_link: unknown link '" + tip_link + "' (links: " + names + ")");

  // Path of joints from the base down to the tip.
  std::vector<urdf::JointConstSharedPtr> path;
  for (auto l = tip; l->name != base_link; l = l->getParent()) {
    if (!l->parent_joint)
      throw ModelError("tip_link: '" + tip_link + "' is not below base_link '" + base_link + "'");
    path.insert(path.begin(), l->parent_joint);
  }

  std::vector<Joint> joints;
  Pose X;  // pose of the current URDF link frame in the current body frame
  for (const auto& uj : path) {
    if (uj->mimic) throw ModelError("urdf: joint '" + uj->name + "' is a mimic joint; not supported in a chain");
    const auto child = m.getLink(uj->child_link_name);
    const Pose origin = to_pose(uj->parent_to_joint_origin_transform);
    if (uj->type == urdf::Joint::FIXED) {
      X = X * origin;
    } else if (is_moving(uj->type)) {
      const Eigen::Vector3d a(uj->axis.x, uj->axis.y, uj->axis.z);
      if (!a.allFinite() || a.norm() < 1e-12)
        throw ModelError("urdf: joint '" + uj->name + "' has a zero or non-finite axis");
      Pose Ra;
      Ra.R = z_onto(a.normalized());
      Joint j;
      j.name = uj->name;
      j.link_name = child->name;
      j.placement = X * origin * Ra;
      j.limits = to_limits(*uj);
      j.friction = to_friction(*uj);
      joints.push_back(j);
      X = Ra.inverse();  // child link frame seen from the new body frame
    } else {
      throw ModelError("urdf: joint '" + uj->name + "' is " + type_name(uj->type) +
                       "; only revolute, continuous and fixed joints are supported");
    }
    // Once the chain moves, `child` and everything rigidly attached to it off
    // the path belong to the current body (the next path link has its own step).
    if (!joints.empty()) {
      std::string on_path;
      for (const auto& cj : child->child_joints)
        for (const auto& pj : path)
          if (pj == cj) on_path = cj->child_link_name;
      if (child->name == tip_link) {
        // Below the tip: not part of the model, only the tip's own inertial.
        if (child->inertial && child->inertial->mass > 0.0)
          joints.back().link = combine(joints.back().link, transform(to_inertial(*child->inertial), X));
      } else {
        merge_rigid_subtree(*child, X, on_path, joints.back().link);
      }
    }
  }
  if (joints.empty())
    throw ModelError("urdf: no revolute joint between '" + base_link + "' and '" + tip_link + "'");
  for (const Joint& j : joints)
    if (!(j.link.mass > 0.0))
      throw ModelError("urdf: link '" + j.link_name + "' (moved by joint '" + j.name +
                       "') has no <inertial> with a positive mass");
  return ArmModel(m.getName(), base_link, tip_link, std::move(joints), X);
}

}  // namespace

ArmModel load_urdf_string(const std::string& xml, const std::string& base_link, const std::string& tip_link) {
  urdf::ModelInterfaceSharedPtr m;
  {
    ErrorCollector errors;
    m = urdf::parseURDF(xml);
    if (!m) throw ModelError("urdf: cannot parse: " + (errors.messages().empty() ? "malformed XML" : errors.messages()));
  }
  return build(*m, base_link, tip_link);
}

ArmModel load_urdf_file(const std::string& path, const std::string& base_link, const std::string& tip_link) {
  std::ifstream f(path);
  if (!f) throw ModelError("urdf: cannot read file '" + path + "'");
  std::stringstream s;
  s << f.rdbuf();
  return load_urdf_string(s.str(), base_link, tip_link);
}

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// (+ 0.0 turns -0 into 0.)
std::string vec(const Eigen::Vector3d& v) { return num(v.x() + 0.0) + " " + num(v.y() + 0.0) + " " + num(v.z() + 0.0); }

// URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d rpy(const Eigen::Matrix3d& R) {
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  if (std::hypot(R(0, 0), R(1, 0)) < 1e-12) return {std::atan2(-R(1, 2), R(1, 1)), pitch, 0.0};
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

std::string origin(const Pose& P) {
  return "<origin xyz=\"" + vec(P.p) + "\" rpy=\"" + vec(rpy(P.R)) + "\"/>";
}

}  // namespace

std::string to_urdf(const ArmModel& model) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<robot name=\"" << model.name() << "\">\n";
  out << "  <link name=\"" << model.base_link() << "\"/>\n";
  std::string parent = model.base_link();
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joint(i);
    const JointLimits& L = j.limits;
    const bool bounded = std::isfinite(L.lower) && std::isfinite(L.upper);
    const auto zero_if_inf = [](double v) { return std::isfinite(v) ? v : 0.0; };
    out << "  <joint name=\"" << j.name << "\" type=\"" << (bounded ? "revolute" : "continuous") << "\">\n"
        << "    <parent link=\"" << parent << "\"/>\n    <child link=\"" << j.link_name << "\"/>\n"
        << "    " << origin(j.placement) << "\n    <axis xyz=\"0 0 1\"/>\n    <limit";
    if (bounded) out << " lower=\"" << num(L.lower) << "\" upper=\"" << num(L.upper) << "\"";
    out << " effort=\"" << num(zero_if_inf(L.torque_peak)) << "\" velocity=\"" << num(zero_if_inf(L.velocity))
        << "\"/>\n";
    if (j.friction.viscous != 0.0 || j.friction.coulomb != 0.0)
      out << "    <dynamics damping=\"" << num(j.friction.viscous) << "\" friction=\"" << num(j.friction.coulomb)
          << "\"/>\n";
    out << "  </joint>\n";
    const Eigen::Matrix3d& I = j.link.inertia;
    out << "  <link name=\"" << j.link_name << "\">\n    <inertial>\n      <origin xyz=\"" << vec(j.link.com)
        << "\" rpy=\"0 0 0\"/>\n      <mass value=\"" << num(j.link.mass) << "\"/>\n"
        << "      <inertia ixx=\"" << num(I(0, 0)) << "\" ixy=\"" << num(I(0, 1)) << "\" ixz=\"" << num(I(0, 2))
        << "\" iyy=\"" << num(I(1, 1)) << "\" iyz=\"" << num(I(1, 2)) << "\" izz=\"" << num(I(2, 2))
        << "\"/>\n    </inertial>\n  </link>\n";
    parent = j.link_name;
  }
  out << "  <joint name=\"" << model.tip_link() << "_joint\" type=\"fixed\">\n    <parent link=\"" << parent
      << "\"/>\n    <child link=\"" << model.tip_link() << "\"/>\n    " << origin(model.tip_placement())
      << "\n  </joint>\n  <link name=\"" << model.tip_link() << "\"/>\n</robot>\n";
  return out.str();
}

}  // namespace mobman
