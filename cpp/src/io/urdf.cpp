#include "mobman/io/urdf.hpp"

#include <console_bridge/console.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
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
    // console_bridge cuts long messages at a byte count, possibly inside a
    // UTF-8 sequence: only the well-formed prefix is kept (the text reaches Python as str).
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      messages_ += (messages_.empty() ? "" : "; ") + text.substr(0, utf8_valid_prefix(text));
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

// An <origin> within the model's domain (the composed placements are checked
// again by ArmModel; this names the URDF element).
Pose checked_pose(const urdf::Pose& u, const std::string& element) {
  const Pose P = to_pose(u);
  if (!P.R.allFinite() || !P.p.allFinite()) throw ModelError("urdf: " + element + " origin: must be finite");
  validate_position(P.p, "urdf: " + element + " origin xyz");
  return P;
}

Pose joint_origin(const urdf::Joint& j) {
  return checked_pose(j.parent_to_joint_origin_transform, "joint '" + j.name + "'");
}

Inertial to_inertial(const urdf::Link& link) {
  const urdf::Inertial& u = *link.inertial;
  Inertial in;
  const Pose O = checked_pose(u.origin, "link '" + link.name + "' <inertial>");
  in.mass = u.mass;
  in.com = O.p;
  Eigen::Matrix3d I;
  I << u.ixx, u.ixy, u.ixz, u.ixy, u.iyy, u.iyz, u.ixz, u.iyz, u.izz;
  in.inertia = O.R * I * O.R.transpose();
  validate_inertial(in, "urdf: link '" + link.name + "' <inertial>");
  return in;
}

// Adds to `body` the inertial of `link` (if it has one), whose frame has pose X in the body frame.
void add_inertial(const urdf::Link& link, const Pose& X, Inertial& body) {
  if (link.inertial) body = combine(body, transform(to_inertial(link), X));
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
// everything attached to it by fixed joints, except the child `skip`. A loop,
// not a recursion: a fixed side chain may be as deep as the file is long.
void merge_rigid_subtree(const urdf::ModelInterface& m, const urdf::Link& link, const Pose& X, const std::string& skip,
                         Inertial& body) {
  std::vector<std::pair<const urdf::Link*, Pose>> todo{{&link, X}};
  while (!todo.empty()) {
    const auto [l, P] = todo.back();
    todo.pop_back();
    add_inertial(*l, P, body);
    for (const auto& j : l->child_joints) {
      if (l == &link && j->child_link_name == skip) continue;
      if (j->type != urdf::Joint::FIXED)
        throw ModelError("urdf: link '" + l->name + "' has a side branch through " + type_name(j->type) +
                         " joint '" + j->name + "': a serial chain from base_link to tip_link is required");
      todo.emplace_back(m.getLink(j->child_link_name).get(), P * joint_origin(*j));
    }
  }
}

// urdfdom keeps only the last of several joints naming the same child link, and
// accepts cycles that do not contain the root: refused here, before any walk
// along the tree (which would otherwise not end).
void require_tree(const urdf::ModelInterface& m) {
  std::map<std::string, const urdf::Joint*> parent_joint;  // child link -> joint
  for (const auto& [name, j] : m.joints_) {
    const auto [it, fresh] = parent_joint.emplace(j->child_link_name, j.get());
    if (!fresh)
      throw ModelError("urdf: link '" + j->child_link_name + "' is the child of two joints, '" + it->second->name +
                       "' and '" + name + "'");
  }
  enum State { kOnWalk = 1, kDone = 2 };
  std::map<std::string, int> state;
  for (const auto& [start, _] : parent_joint) {
    std::vector<std::string> walk;
    for (std::string l = start; state[l] != kDone;) {
      if (state[l] == kOnWalk)
        throw ModelError("urdf: the joints form a cycle: link '" + l + "' is its own ancestor through joint '" +
                         parent_joint.at(l)->name + "' (parent link '" + parent_joint.at(l)->parent_link_name + "')");
      state[l] = kOnWalk;
      walk.push_back(l);
      const auto it = parent_joint.find(l);
      if (it == parent_joint.end()) break;
      l = it->second->parent_link_name;
    }
    for (const std::string& l : walk) state[l] = kDone;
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

  require_tree(m);

  // Path of joints from the base down to the tip.
  std::vector<urdf::JointConstSharedPtr> path;
  for (auto l = tip; l->name != base_link; l = l->getParent()) {
    if (!l->parent_joint)
      throw ModelError("tip_link: '" + tip_link + "' is not below base_link '" + base_link + "'");
    path.push_back(l->parent_joint);
  }
  std::reverse(path.begin(), path.end());

  std::vector<Joint> joints;
  Pose X;  // pose of the current URDF link frame in the current body frame
  for (size_t k = 0; k < path.size(); ++k) {
    const auto& uj = path[k];
    if (uj->mimic) throw ModelError("urdf: joint '" + uj->name + "' is a mimic joint; not supported in a chain");
    const auto child = m.getLink(uj->child_link_name);
    const Pose origin = joint_origin(*uj);
    if (uj->type == urdf::Joint::FIXED) {
      X = X * origin;
    } else if (is_moving(uj->type)) {
      const Eigen::Vector3d a(uj->axis.x, uj->axis.y, uj->axis.z);
      if (!a.allFinite() || a.stableNorm() < 1e-12)
        throw ModelError("urdf: joint '" + uj->name + "' has a zero or non-finite axis");
      Pose Ra;
      Ra.R = z_onto(a.stableNormalized());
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
      if (child->name == tip_link) {
        add_inertial(*child, X, joints.back().link);  // what hangs below the tip is not part of the model
      } else {
        merge_rigid_subtree(m, *child, X, path[k + 1]->child_link_name, joints.back().link);
      }
    }
  }
  if (joints.empty())
    throw ModelError("urdf: no revolute joint between '" + base_link + "' and '" + tip_link + "'");
  for (const Joint& j : joints)
    if (!(j.link.mass > 0.0))
      throw ModelError("urdf: link '" + j.link_name + "' (moved by joint '" + j.name +
                       "') has no <inertial>, neither itself nor a link fixed to it");
  return ArmModel(m.getName(), base_link, tip_link, std::move(joints), X);
}

}  // namespace

namespace {

// Deepest element nesting accepted. TinyXML parses nested elements by
// recursion, so unbounded depth overflows the stack; URDF nests 4 deep.
constexpr int kMaxXmlDepth = 100;

[[noreturn]] void malformed(const std::string& what, size_t offset) {
  throw ModelError("urdf: cannot parse: " + what + " at offset " + std::to_string(offset));
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Index just past the start tag that begins at x[i] == '<' (attributes
// quoted, as XML requires); sets `closed` for an empty-element tag "<a/>".
// Anything else in a tag is refused here, so that the nesting counted below
// is the one TinyXML will see.
size_t skip_start_tag(const std::string& x, size_t i, bool& closed) {
  const size_t start = i;
  size_t k = i + 1;
  while (k < x.size() && !is_space(x[k]) && x[k] != '/' && x[k] != '>') {
    if (x[k] == '"' || x[k] == '\'' || x[k] == '=') malformed("unexpected character in an element name", k);
    ++k;
  }
  for (;;) {
    while (k < x.size() && is_space(x[k])) ++k;
    if (k >= x.size()) malformed("unterminated tag", start);
    if (x[k] == '>' || x.compare(k, 2, "/>") == 0) {
      closed = x[k] == '/';
      return k + (closed ? 2 : 1);
    }
    while (k < x.size() && !is_space(x[k]) && x[k] != '=' && x[k] != '>' && x[k] != '/') {
      if (x[k] == '"' || x[k] == '\'') malformed("unexpected quote in an attribute name", k);
      ++k;
    }
    while (k < x.size() && is_space(x[k])) ++k;
    if (k >= x.size() || x[k] != '=') malformed("attribute without '=\"value\"'", k);
    ++k;
    while (k < x.size() && is_space(x[k])) ++k;
    if (k >= x.size() || (x[k] != '"' && x[k] != '\'')) malformed("attribute value without quotes", k);
    const size_t end = x.find(x[k], k + 1);
    if (end == std::string::npos) malformed("unterminated attribute value", k);
    k = end + 1;
  }
}

// Refuses text that urdfdom/TinyXML would mishandle: bytes that are not
// UTF-8 text (names reach Python as str), NUL (TinyXML stops reading there),
// and elements nested deeper than kMaxXmlDepth (its recursion would overflow
// the stack). One pass, no allocation; comments, CDATA, declarations and
// DOCTYPE do not nest, and are skipped as TinyXML skips them.
void check_text(const std::string& x) {
  require_utf8(x, "urdf: text");
  if (const size_t nul = x.find('\0'); nul != std::string::npos)
    throw ModelError("urdf: text: NUL byte at offset " + std::to_string(nul));
  int depth = 0;
  const auto past = [&](size_t from, const char* end) {
    const size_t k = x.find(end, from);
    return k == std::string::npos ? x.size() : k + std::strlen(end);
  };
  for (size_t i = x.find('<'); i != std::string::npos; i = x.find('<', i)) {
    const auto next = static_cast<unsigned char>(i + 1 < x.size() ? x[i + 1] : ' ');
    if (x.compare(i, 4, "<!--") == 0) {
      i = past(i + 4, "-->");
    } else if (x.compare(i, 9, "<![CDATA[") == 0) {
      i = past(i + 9, "]]>");
    } else if (next == '/') {
      depth = std::max(depth - 1, 0);
      i = past(i, ">");
    } else if (std::isalpha(next) || next == '_' || next >= 0x7f) {
      bool closed = false;
      const size_t start = i;
      i = skip_start_tag(x, i, closed);
      if (!closed && ++depth > kMaxXmlDepth)
        throw ModelError("urdf: cannot parse: elements nested deeper than " + std::to_string(kMaxXmlDepth) +
                         " at offset " + std::to_string(start));
    } else {
      i = past(i, ">");  // <?...>, <!DOCTYPE ...>, or what TinyXML reads as unknown up to '>'
    }
  }
}

}  // namespace

ArmModel load_urdf_string(const std::string& xml, const std::string& base_link, const std::string& tip_link) {
  check_text(xml);
  urdf::ModelInterfaceSharedPtr m;
  {
    ErrorCollector errors;
    m = urdf::parseURDF(xml);
    if (!m) throw ModelError("urdf: cannot parse: " + (errors.messages().empty() ? "malformed XML" : errors.messages()));
  }
  return build(*m, base_link, tip_link);
}

ArmModel load_urdf_file(const std::string& path, const std::string& base_link, const std::string& tip_link) {
  const auto cannot = [&](const std::string& why) { return ModelError("urdf: cannot read '" + path + "': " + why); };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw cannot("is a directory");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw cannot(std::strerror(errno));
  std::stringstream s;
  s << f.rdbuf();
  if (f.bad()) throw cannot("read error");
  try {
    return load_urdf_string(s.str(), base_link, tip_link);
  } catch (const ModelError& e) {
    throw ModelError(path + ": " + e.what());
  }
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

std::string origin(const Pose& P) {
  return "<origin xyz=\"" + vec(P.p) + "\" rpy=\"" + vec(roll_pitch_yaw(P.R)) + "\"/>";
}

// An attribute value: the characters XML reserves, escaped (names are
// validate_name's: UTF-8 without control characters, so nothing else needs it).
std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// "<tip>_joint", lengthened until no joint of the model has that name.
std::string tip_joint_name(const ArmModel& model) {
  std::string name = model.tip_link() + "_joint";
  const auto taken = [&] {
    for (const Joint& j : model.joints())
      if (j.name == name) return true;
    return false;
  };
  while (taken()) name += "_";
  return name;
}

void write_joint(std::ostream& out, const Joint& j, const std::string& parent, const Pose& placement,
                 const Eigen::Vector3d& axis) {
  const JointLimits& L = j.limits;
  const bool bounded = std::isfinite(L.lower) && std::isfinite(L.upper);
  const auto zero_if_inf = [](double v) { return std::isfinite(v) ? v : 0.0; };
  out << "  <joint name=\"" << esc(j.name) << "\" type=\"" << (bounded ? "revolute" : "continuous") << "\">\n"
      << "    <parent link=\"" << esc(parent) << "\"/>\n    <child link=\"" << esc(j.link_name) << "\"/>\n"
      << "    " << origin(placement) << "\n    <axis xyz=\"" << vec(axis) << "\"/>\n    <limit";
  if (bounded) out << " lower=\"" << num(L.lower) << "\" upper=\"" << num(L.upper) << "\"";
  out << " effort=\"" << num(zero_if_inf(L.torque_peak)) << "\" velocity=\"" << num(zero_if_inf(L.velocity))
      << "\"/>\n";
  if (j.friction.viscous != 0.0 || j.friction.coulomb != 0.0)
    out << "    <dynamics damping=\"" << num(j.friction.viscous) << "\" friction=\"" << num(j.friction.coulomb)
        << "\"/>\n";
  out << "  </joint>\n";
}

void write_link(std::ostream& out, const std::string& name, const Inertial& in) {
  const Eigen::Matrix3d& I = in.inertia;
  out << "  <link name=\"" << esc(name) << "\">\n    <inertial>\n      <origin xyz=\"" << vec(in.com)
      << "\" rpy=\"0 0 0\"/>\n      <mass value=\"" << num(in.mass) << "\"/>\n"
      << "      <inertia ixx=\"" << num(I(0, 0)) << "\" ixy=\"" << num(I(0, 1)) << "\" ixz=\"" << num(I(0, 2))
      << "\" iyy=\"" << num(I(1, 1)) << "\" iyz=\"" << num(I(1, 2)) << "\" izz=\"" << num(I(2, 2))
      << "\"/>\n    </inertial>\n  </link>\n";
}

}  // namespace

namespace {

// The arm's links and joints, from its base link (written first) to the tip.
void write_chain(std::ostream& out, const ArmModel& model) {
  out << "  <link name=\"" << esc(model.base_link()) << "\"/>\n";
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  // A tip that is the last joint's link (ArmModel allows it when the tip frame's
  // origin is on that joint's axis) is that link's URDF frame: the last joint
  // then places the tip frame, with the axis and inertial expressed in it.
  const bool tip_is_last_link = model.tip_link() == model.joints().back().link_name;
  std::string parent = model.base_link();
  for (int i = 0; i < model.dof(); ++i) {
    const Joint& j = model.joint(i);
    if (tip_is_last_link && i + 1 == model.dof()) {
      const Pose& T = model.tip_placement();
      write_joint(out, j, parent, j.placement * T, T.R.transpose() * z);
      write_link(out, j.link_name, transform(j.link, T.inverse()));
    } else {
      write_joint(out, j, parent, j.placement, z);
      write_link(out, j.link_name, j.link);
    }
    parent = j.link_name;
  }
  if (!tip_is_last_link)
    out << "  <joint name=\"" << esc(tip_joint_name(model)) << "\" type=\"fixed\">\n    <parent link=\""
        << esc(parent) << "\"/>\n    <child link=\"" << esc(model.tip_link()) << "\"/>\n    "
        << origin(model.tip_placement()) << "\n  </joint>\n  <link name=\"" << esc(model.tip_link()) << "\"/>\n";
}

// "mount_joint", lengthened until no joint of the arm has that name.
std::string mount_joint_name(const ArmModel& arm) {
  std::string name = "mount_joint";
  const auto taken = [&] {
    for (const Joint& j : arm.joints())
      if (j.name == name) return true;
    return name == tip_joint_name(arm);
  };
  while (taken()) name += "_";
  return name;
}

}  // namespace

std::string to_urdf(const ArmModel& model) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<robot name=\"" << esc(model.name()) << "\">\n";
  write_chain(out, model);
  out << "</robot>\n";
  return out.str();
}

std::string to_urdf(const MobileManipulator& model) {
  const BaseParams& b = model.base();
  Inertial base;
  base.mass = b.mass;
  base.com = Eigen::Vector3d(0.0, 0.0, model.body().com_height);
  base.inertia = Eigen::Vector3d(model.body().roll_inertia, model.body().pitch_inertia, b.yaw_inertia).asDiagonal();
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<robot name=\"" << esc(model.name()) << "\">\n";
  write_link(out, model.base_link(), base);
  out << "  <joint name=\"" << esc(mount_joint_name(model.arm())) << "\" type=\"fixed\">\n    <parent link=\""
      << esc(model.base_link()) << "\"/>\n    <child link=\"" << esc(model.arm().base_link()) << "\"/>\n    "
      << origin(model.mount()) << "\n  </joint>\n";
  write_chain(out, model.arm());
  out << "</robot>\n";
  return out.str();
}

}  // namespace mobman

