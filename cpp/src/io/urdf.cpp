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
#include <set>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "mobman/model/model_domain.hpp"
#include "xml_text.hpp"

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
  validate_inertial_part(in, "urdf: link '" + link.name + "' <inertial>");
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

Eigen::Vector3d unit_axis(const urdf::Joint& j) {
  const Eigen::Vector3d a(j.axis.x, j.axis.y, j.axis.z);
  if (!a.allFinite() || a.stableNorm() < 1e-12)
    throw ModelError("urdf: joint '" + j.name + "' has a zero or non-finite axis");
  return a.stableNormalized();
}

// The positions of the joints a load locks (off the chain, above the base),
// from the caller's map, and the record of them.
class Locks {
 public:
  Locks(const urdf::ModelInterface& m, const std::map<std::string, double>& given,
        const std::vector<urdf::JointConstSharedPtr>& chain)
      : m_(m), given_(given) {
    for (const auto& j : chain) chain_.insert(j->name);
  }

  // Pose of j's child link frame in its parent link frame, j at its locked position.
  Pose child_pose(const urdf::Joint& j) {
    const Pose origin = joint_origin(j);
    if (j.type == urdf::Joint::FIXED) return origin;
    if (!is_lockable(j.type))
      throw ModelError("urdf: joint '" + j.name + "' is " + type_name(j.type) +
                       " and off the chain: it cannot be locked (one position per joint: revolute, continuous, "
                       "prismatic or fixed joints only)");
    const double q = position(j);
    locked_.push_back({j.name, q});
    const Eigen::Vector3d a = unit_axis(j);
    Pose motion;
    if (j.type == urdf::Joint::PRISMATIC)
      motion.p = q * a;
    else
      motion.R = Eigen::AngleAxisd(q, a).toRotationMatrix();
    return origin * motion;
  }

  // Every name the caller gave must be a joint this load locked (or a mimic's master).
  void require_all_used() const {
    for (const auto& [name, _] : given_) {
      if (used_.count(name)) continue;
      const auto j = m_.getJoint(name);
      std::string why = !j ? "not a joint of the document"
                        : chain_.count(name) ? "a joint of the chain (only joints off it are locked)"
                        : j->type == urdf::Joint::FIXED ? "a fixed joint"
                                                        : "not part of the model (neither above base_link nor "
                                                          "attached below a moving link of the chain)";
      std::string here;
      for (const auto& l : locked_) here += (here.empty() ? "" : ", ") + l.name;
      throw ModelError("locked: '" + name + "' is " + why + "; joints locked here: " + (here.empty() ? "none" : here));
    }
  }

  std::vector<ChainExtraction::LockedJoint> take() { return std::move(locked_); }

 private:
  static bool is_lockable(int type) { return is_moving(type) || type == urdf::Joint::PRISMATIC; }

  // A mimic follows its master, which must be lockable itself.
  double position(const urdf::Joint& j) {
    if (!j.mimic) return given_or_zero(j);
    const std::string& master_name = j.mimic->joint_name;
    const std::string what = "urdf: joint '" + j.name + "' mimics '" + master_name + "'";
    if (given_.count(j.name))
      throw ModelError("locked: '" + j.name + "' mimics '" + master_name + "': give the position of '" +
                       master_name + "'");
    const auto master = m_.getJoint(master_name);
    if (!master) throw ModelError(what + ", which is not a joint of the document");
    if (chain_.count(master_name)) throw ModelError(what + ", a joint of the chain: it cannot be locked");
    if (master->mimic || !is_lockable(master->type))
      throw ModelError(what + ", which is " + (master->mimic ? "a mimic joint" : type_name(master->type)) +
                       ": it cannot be locked");
    const double qm = given_or_zero(*master);
    return checked(j, j.mimic->multiplier * qm + j.mimic->offset,
                   " (mimic of '" + master_name + "' at " + format_value(qm) + ": " +
                       format_value(j.mimic->multiplier) + " * " + format_value(qm) + " + " +
                       format_value(j.mimic->offset) + ")");
  }

  double given_or_zero(const urdf::Joint& j) {
    const auto it = given_.find(j.name);
    if (it == given_.end()) return checked(j, 0.0, " (the default: give its position in locked)");
    used_.insert(j.name);
    return checked(j, it->second, "");
  }

  // q within the model's domain and within j's limits; `note` says where q comes from.
  static double checked(const urdf::Joint& j, double q, const std::string& note) {
    const bool prismatic = j.type == urdf::Joint::PRISMATIC;
    const double bound = prismatic ? model_domain::kLength : model_domain::kPosition;
    const std::string at =
        "locked: joint '" + j.name + "' at " + format_value(q) + (prismatic ? " m" : " rad") + note;
    if (!(std::abs(q) <= bound)) throw ModelError(at + ": must be finite, |q| <= " + format_value(bound));
    if (j.type != urdf::Joint::CONTINUOUS && j.limits && !(q >= j.limits->lower && q <= j.limits->upper))
      throw ModelError(at + ": outside its limits [" + format_value(j.limits->lower) + ", " +
                       format_value(j.limits->upper) + "]");
    return q;
  }

  const urdf::ModelInterface& m_;
  const std::map<std::string, double>& given_;
  std::set<std::string> chain_, used_;
  std::vector<ChainExtraction::LockedJoint> locked_;
};

// Adds to `body` (the moving body of the link `body_link`) the inertial of
// `link` (if it has one), whose frame has pose X in the body frame; records
// the link unless it is the body's own.
void merge_link(const urdf::Link& link, const Pose& X, const std::string& body_link, ChainExtraction& ex,
                Inertial& body) {
  if (link.inertial) {
    const Inertial part = to_inertial(link);
    if (part.mass > 0.0) body = combine(body, transform(part, X));
  }
  if (link.name != body_link) ex.merged_links.push_back({link.name, body_link});
}

// merge_link of `link` and of everything attached below it, except the child
// `skip`, movable joints locked. A loop, not a recursion: a side chain may be
// as deep as the file is long.
void merge_subtree(const urdf::ModelInterface& m, const urdf::Link& link, const Pose& X, const std::string& skip,
                   const std::string& body_link, Locks& locks, ChainExtraction& ex, Inertial& body) {
  std::vector<std::pair<const urdf::Link*, Pose>> todo{{&link, X}};
  while (!todo.empty()) {
    const auto [l, P] = todo.back();
    todo.pop_back();
    merge_link(*l, P, body_link, ex, body);
    // Locked in urdfdom's order of the children, pushed reversed so that they are visited in it.
    const size_t first = todo.size();
    for (const auto& j : l->child_joints) {
      if (l == &link && j->child_link_name == skip) continue;
      todo.emplace_back(m.getLink(j->child_link_name).get(), P * locks.child_pose(*j));
    }
    std::reverse(todo.begin() + static_cast<std::ptrdiff_t>(first), todo.end());
  }
}

// The joints from base down to tip; names both links and the path up from
// the tip when the base is not on it.
std::vector<urdf::JointConstSharedPtr> chain_path(const urdf::ModelInterface& m, const urdf::Link& base,
                                                  const urdf::Link& tip) {
  std::vector<urdf::JointConstSharedPtr> path;
  std::string walked = "'" + tip.name + "'";
  for (const urdf::Link* l = &tip; l->name != base.name;) {
    if (!l->parent_joint)
      throw ModelError("tip_link: '" + tip.name + "' is not below base_link '" + base.name +
                       "': the path up from the tip, " + walked + ", ends at the root without passing it");
    path.push_back(l->parent_joint);
    l = m.getLink(l->parent_joint->parent_link_name).get();
    walked += " -> '" + l->name + "'";
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// Pose of the base in the root frame, the joints above the base locked (root first).
Pose base_in_root(const urdf::ModelInterface& m, const urdf::Link& base, Locks& locks) {
  std::vector<urdf::JointConstSharedPtr> above;
  for (const urdf::Link* l = &base; l->parent_joint; l = m.getLink(l->parent_joint->parent_link_name).get())
    above.push_back(l->parent_joint);
  Pose X;
  for (auto it = above.rbegin(); it != above.rend(); ++it) X = X * locks.child_pose(**it);
  return X;
}

// A path joint as a model joint: X is the pose of its parent link frame in the current body frame.
Joint chain_joint(const urdf::Joint& uj, const Pose& X, Pose& Ra) {
  Ra = Pose{};
  Ra.R = z_onto(unit_axis(uj));
  Joint j;
  j.name = uj.name;
  j.link_name = uj.child_link_name;
  j.placement = X * joint_origin(uj) * Ra;
  j.limits = to_limits(uj);
  j.friction = to_friction(uj);
  return j;
}

ArmModel build(const urdf::ModelInterface& m, const std::string& base_link, const std::string& tip_link,
               const UrdfOptions& options) {
  auto base = m.getLink(base_link);
  auto tip = m.getLink(tip_link);
  std::string names;
  for (const auto& [name, _] : m.links_) names += (names.empty() ? "" : ", ") + name;
  if (!base) throw ModelError("base_link: unknown link '" + base_link + "' (links: " + names + ")");
  if (!tip) throw ModelError("tip_link: unknown link '" + tip_link + "' (links: " + names + ")");

  require_tree(m);
  const std::vector<urdf::JointConstSharedPtr> path = chain_path(m, *base, *tip);
  Locks locks(m, options.locked, path);
  ChainExtraction ex;
  ex.root_link = m.getRoot() ? m.getRoot()->name : base_link;
  ex.base_in_root = base_in_root(m, *base, locks);

  std::vector<Joint> joints;
  Pose X;  // pose of the current URDF link frame in the current body frame
  for (size_t k = 0; k < path.size(); ++k) {
    const urdf::Joint& uj = *path[k];
    if (uj.mimic) throw ModelError("urdf: joint '" + uj.name + "' is a mimic joint; not supported in a chain");
    if (uj.type == urdf::Joint::FIXED) {
      X = X * joint_origin(uj);
    } else if (is_moving(uj.type)) {
      Pose Ra;
      joints.push_back(chain_joint(uj, X, Ra));
      X = Ra.inverse();  // child link frame seen from the new body frame
    } else {
      throw ModelError("urdf: joint '" + uj.name + "' is " + type_name(uj.type) +
                       "; only revolute, continuous and fixed joints are supported");
    }
    // Once the chain moves, the child and what hangs off the chain below it
    // belong to the current body (the next path link has its own step).
    if (joints.empty()) continue;
    const urdf::Link& child = *m.getLink(uj.child_link_name);
    Joint& body = joints.back();
    if (k + 1 < path.size())
      merge_subtree(m, child, X, path[k + 1]->child_link_name, body.link_name, locks, ex, body.link);
    else if (options.include_below_tip)
      merge_subtree(m, child, X, "", body.link_name, locks, ex, body.link);
    else
      merge_link(child, X, body.link_name, ex, body.link);
  }
  if (joints.empty())
    throw ModelError("urdf: no revolute joint between '" + base_link + "' and '" + tip_link + "'");
  for (const Joint& j : joints)
    if (!(j.link.mass > 0.0))
      throw ModelError("urdf: link '" + j.link_name + "' (moved by joint '" + j.name +
                       "') has no <inertial>, neither itself nor a link attached to it");
  locks.require_all_used();
  ex.locked_joints = locks.take();
  return ArmModel(m.getName(), base_link, tip_link, std::move(joints), X, std::move(ex));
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

namespace {

// urdfdom's links own their children (shared pointers): in a URDF with a cycle
// (refused by require_tree) the links of the cycle own each other and outlive
// the model. Releasing every link's children when the model goes breaks it.
struct ParsedUrdf {
  urdf::ModelInterfaceSharedPtr model;
  ~ParsedUrdf() {
    if (!model) return;
    for (auto& named : model->links_) {
      named.second->child_links.clear();
      named.second->child_joints.clear();
    }
  }
};

}  // namespace

ArmModel load_urdf_string(const std::string& xml, const std::string& base_link, const std::string& tip_link,
                          const UrdfOptions& options) {
  check_text(xml);
  ParsedUrdf parsed;
  urdf::ModelInterfaceSharedPtr& m = parsed.model;
  {
    ErrorCollector errors;
    m = urdf::parseURDF(xml);
    // urdfdom reports some values it cannot read (a mass "nan") and goes on
    // with a default (an inertial of zeros: a massless frame): refused too.
    if (!m || !errors.messages().empty())
      throw ModelError("urdf: cannot parse: " + (errors.messages().empty() ? "malformed XML" : errors.messages()));
  }
  return build(*m, base_link, tip_link, options);
}

ArmModel load_urdf_file(const std::string& path, const std::string& base_link, const std::string& tip_link,
                        const UrdfOptions& options) {
  const auto cannot = [&](const std::string& why) { return ModelError("urdf: cannot read '" + path + "': " + why); };
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw cannot("is a directory");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw cannot(std::strerror(errno));
  std::stringstream s;
  s << f.rdbuf();
  if (f.bad()) throw cannot("read error");
  try {
    return load_urdf_string(s.str(), base_link, tip_link, options);
  } catch (const ModelError& e) {
    throw ModelError(path + ": " + e.what());
  }
}

namespace {

using xml::esc;
using xml::num;
using xml::vec;

std::string origin(const Pose& P) {
  return "<origin xyz=\"" + vec(P.p) + "\" rpy=\"" + vec(roll_pitch_yaw(P.R)) + "\"/>";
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
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<robot name=\"" << esc(model.name()) << "\">\n";
  write_link(out, model.base_link(), model.base_body_inertial());
  out << "  <joint name=\"" << esc(mount_joint_name(model.arm())) << "\" type=\"fixed\">\n    <parent link=\""
      << esc(model.base_link()) << "\"/>\n    <child link=\"" << esc(model.arm().base_link()) << "\"/>\n    "
      << origin(model.mount()) << "\n  </joint>\n";
  write_chain(out, model.arm());
  out << "</robot>\n";
  return out.str();
}

}  // namespace mobman

