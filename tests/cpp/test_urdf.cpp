// URDF loading, refusal of what is not a serial revolute chain, round trip.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "mobman/dynamics/gravity.hpp"
#include "mobman/kinematics/forward_kinematics.hpp"
#include "mobman/model/model_domain.hpp"
#include "test_support.hpp"

namespace mobman {
namespace {

const char* kInertial = R"(<inertial><origin xyz="0.01 0.02 0.1" rpy="0.1 0.2 0.3"/><mass value="1.5"/>
  <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0" izz="0.015"/></inertial>)";

std::string link(const std::string& name, bool inertial = true) {
  return "<link name=\"" + name + "\">" + (inertial ? kInertial : "") + "</link>";
}
std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& axis = "0 1 0") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" +
         child + "\"/><origin xyz=\"0.1 0 0.2\" rpy=\"0.3 -0.2 0.1\"/><axis xyz=\"" + axis +
         "\"/><limit lower=\"-2\" upper=\"2\" effort=\"10\" velocity=\"1\"/></joint>";
}
std::string robot(const std::string& body) { return "<robot name=\"r\">" + body + "</robot>"; }

std::string three_link() {
  return robot(link("base", false) + link("a") + link("b") + link("tool", false) + joint("j1", "revolute", "base", "a") +
               joint("j2", "continuous", "a", "b", "1 0 0") + joint("jt", "fixed", "b", "tool"));
}

std::string error_of(const std::string& xml, const std::string& base, const std::string& tip) {
  try {
    load_urdf_string(xml, base, tip);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(Urdf, LoadsASerialChain) {
  const ArmModel m = load_urdf_string(three_link(), "base", "tool");
  EXPECT_EQ(m.dof(), 2);
  EXPECT_DOUBLE_EQ(m.total_mass(), 3.0);
  EXPECT_EQ(m.joint(0).limits.lower, -2.0);
  EXPECT_TRUE(std::isinf(m.joint(1).limits.upper));  // continuous
  EXPECT_EQ(m.joint(1).limits.torque_peak, 10.0);
}

TEST(Urdf, AxesAreRotatedOntoZ) {
  // The same geometry with axis z and with axis y preceded by Rx(-90 deg).
  const std::string base = link("base", false) + link("a") + link("tip", false);
  const std::string fixed = "<joint name=\"jt\" type=\"fixed\"><parent link=\"a\"/><child link=\"tip\"/>"
                            "<origin xyz=\"0.3 0.1 0\"/></joint>";
  const std::string ja = "<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/>"
                         "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
  const std::string jb = "<joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/>"
                         "<origin rpy=\"-1.5707963267948966 0 0\"/><axis xyz=\"0 1 0\"/>"
                         "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
  const ArmModel a = load_urdf_string(robot(base + ja + fixed), "base", "a");
  const ArmModel b = load_urdf_string(robot(base + jb + fixed), "base", "a");
  for (double q : {-0.9, 0.0, 0.4}) {
    Eigen::VectorXd qv(1);
    qv << q;
    // The link frame of b is a's frame turned by Rx(-90deg): compare tip origins.
    EXPECT_NEAR(forward_kinematics(a, qv).p.z(), forward_kinematics(b, qv).p.z(), 1e-15);
  }
}

TEST(Urdf, RefusesWhatIsNotASerialRevoluteChain) {
  EXPECT_NE(error_of("<robot", "a", "b").find("cannot parse"), std::string::npos);
  EXPECT_NE(error_of(three_link(), "nope", "tool").find("unknown link 'nope'"), std::string::npos);
  EXPECT_NE(error_of(three_link(), "base", "nope").find("tip_link"), std::string::npos);
  EXPECT_NE(error_of(three_link(), "tool", "base").find("not below"), std::string::npos);
  const std::string prismatic =
      robot(link("base", false) + link("a") + joint("j1", "prismatic", "base", "a"));
  EXPECT_NE(error_of(prismatic, "base", "a").find("prismatic"), std::string::npos);
  const std::string floating = robot(link("base", false) + link("a") + joint("j1", "floating", "base", "a"));
  EXPECT_NE(error_of(floating, "base", "a").find("floating"), std::string::npos);
  const std::string massless = robot(link("base", false) + link("a", false) + joint("j1", "revolute", "base", "a"));
  EXPECT_NE(error_of(massless, "base", "a").find("no <inertial>"), std::string::npos);
  // A side branch through a joint that one position cannot lock.
  const std::string branch = robot(link("base", false) + link("a") + link("b") + link("c") +
                                   joint("j1", "revolute", "base", "a") + joint("j2", "revolute", "a", "b") +
                                   joint("j3", "floating", "a", "c"));
  EXPECT_NE(error_of(branch, "base", "b").find("joint 'j3' is floating and off the chain: it cannot be locked"),
            std::string::npos);
  const std::string fixed_only = robot(link("base", false) + link("tool", false) + joint("j", "fixed", "base", "tool"));
  EXPECT_NE(error_of(fixed_only, "base", "tool").find("no revolute joint"), std::string::npos);
  EXPECT_THROW(load_urdf_file("/nonexistent.urdf", "a", "b"), ModelError);
}

TEST(Urdf, FixedSideBranchesAreMerged) {
  const std::string xml = robot(link("base", false) + link("a") + link("cam") + link("tip", false) +
                                joint("j1", "revolute", "base", "a") + joint("jc", "fixed", "a", "cam") +
                                joint("jt", "fixed", "a", "tip"));
  EXPECT_DOUBLE_EQ(load_urdf_string(xml, "base", "tip").total_mass(), 3.0);
}

std::string error_of(const std::string& xml, const std::string& base, const std::string& tip,
                     const UrdfOptions& options) {
  try {
    load_urdf_string(xml, base, tip, options);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

// base -j1-> a -jt(fixed)-> tip -jh(fixed)-> hand -f1(prismatic)-> left, -f2(mimic of f1)-> right.
std::string with_hand(const std::string& f1_type = "prismatic", const std::string& f1_origin = "0.1 0 0.2") {
  const std::string f1 = "<joint name=\"f1\" type=\"" + f1_type + "\"><parent link=\"hand\"/><child link=\"left\"/>"
                         "<origin xyz=\"" + f1_origin + "\" rpy=\"0.3 -0.2 0.1\"/><axis xyz=\"0 1 0\"/>"
                         "<limit lower=\"0\" upper=\"0.04\" effort=\"10\" velocity=\"1\"/></joint>";
  const std::string f2 = "<joint name=\"f2\" type=\"prismatic\"><parent link=\"hand\"/><child link=\"right\"/>"
                         "<origin xyz=\"0 0.1 0\"/><axis xyz=\"0 -1 0\"/><mimic joint=\"f1\" multiplier=\"0.5\" offset=\"0.01\"/>"
                         "<limit lower=\"0\" upper=\"0.04\" effort=\"10\" velocity=\"1\"/></joint>";
  return robot(link("base", false) + link("a") + link("tip", false) + link("hand") + link("left") + link("right") +
               joint("j1", "revolute", "base", "a") + joint("jt", "fixed", "a", "tip") +
               joint("jh", "fixed", "tip", "hand") + f1 + f2);
}

TEST(Urdf, WhatHangsBelowTheTipIsMergedWithItsJointsLocked) {
  const ArmModel m = load_urdf_string(with_hand(), "base", "tip");
  EXPECT_DOUBLE_EQ(m.total_mass(), 6.0);  // a, hand and both fingers
  const ChainExtraction& ex = m.extraction();
  std::vector<std::string> merged;
  for (const auto& l : ex.merged_links) {
    EXPECT_EQ(l.body, "a");
    merged.push_back(l.link);
  }
  EXPECT_EQ(merged, (std::vector<std::string>{"tip", "hand", "left", "right"}));
  ASSERT_EQ(ex.locked_joints.size(), 2u);
  EXPECT_EQ(ex.locked_joints[0].name, "f1");
  EXPECT_EQ(ex.locked_joints[0].position, 0.0);
  EXPECT_EQ(ex.locked_joints[1].name, "f2");
  EXPECT_DOUBLE_EQ(ex.locked_joints[1].position, 0.01);  // the mimic: 0.5 * 0 + 0.01
  EXPECT_EQ(ex.root_link, "base");

  // Locked at 0.03: the same body as f1 fixed 0.03 further along its axis
  // (y of its frame: rpy (0.3, -0.2, 0.1) turns it) and f2 at 0.5 * 0.03 + 0.01.
  const ArmModel at = load_urdf_string(with_hand(), "base", "tip", UrdfOptions{{{"f1", 0.03}}, true});
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
  const Eigen::Vector3d o = Eigen::Vector3d(0.1, 0, 0.2) + R * Eigen::Vector3d(0, 0.03, 0);
  std::ostringstream xyz;
  xyz.precision(17);
  xyz << o.x() << " " << o.y() << " " << o.z();
  std::string moved = with_hand("fixed", xyz.str());
  const std::string f2_at = "<origin xyz=\"0 0.1 0\"/>";
  moved.replace(moved.find(f2_at), f2_at.size(), "<origin xyz=\"0 0.075 0\"/>");  // 0.1 - (0.5 * 0.03 + 0.01)
  const std::string mimic = "<mimic joint=\"f1\" multiplier=\"0.5\" offset=\"0.01\"/>";
  moved.erase(moved.find(mimic), mimic.size());
  const std::string prismatic = "\"f2\" type=\"prismatic\"";
  moved.replace(moved.find(prismatic), prismatic.size(), "\"f2\" type=\"fixed\"");
  const Inertial &got = at.joint(0).link, want = load_urdf_string(moved, "base", "tip").joint(0).link;
  EXPECT_LT((got.com - want.com).norm(), 1e-15);
  EXPECT_LT((got.inertia - want.inertia).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_GT((got.com - m.joint(0).link.com).norm(), 1e-3);  // the fingers did move
  EXPECT_DOUBLE_EQ(at.extraction().locked_joints[1].position, 0.025);

  // Left out: the last body is the tip link's own (none) and its link's; the tip frame is the same.
  const ArmModel bare = load_urdf_string(with_hand(), "base", "tip", UrdfOptions{{}, false});
  EXPECT_DOUBLE_EQ(bare.total_mass(), 1.5);
  EXPECT_TRUE(bare.extraction().locked_joints.empty());
  ASSERT_EQ(bare.extraction().merged_links.size(), 1u);
  EXPECT_EQ(bare.extraction().merged_links[0].link, "tip");
  EXPECT_EQ(bare.tip_placement().matrix(), m.tip_placement().matrix());
}

TEST(Urdf, LockedPositionsAreCheckedNamingTheJoint) {
  const auto err = [](const std::map<std::string, double>& locked) {
    return error_of(with_hand(), "base", "tip", UrdfOptions{locked, true});
  };
  EXPECT_NE(err({{"nope", 0.0}}).find("locked: 'nope' is not a joint of the document; joints locked here: f1, f2"),
            std::string::npos);
  EXPECT_NE(err({{"j1", 0.0}}).find("'j1' is a joint of the chain"), std::string::npos);
  EXPECT_NE(err({{"jh", 0.0}}).find("'jh' is a fixed joint"), std::string::npos);
  EXPECT_NE(err({{"f1", 0.05}}).find("joint 'f1' at 0.05 m: outside its limits [0, 0.04]"),
            std::string::npos);
  EXPECT_NE(err({{"f1", -1e-9}}).find("outside its limits"), std::string::npos);
  EXPECT_NE(err({{"f1", std::nan("")}}).find("joint 'f1' at nan m: must be finite"), std::string::npos);
  EXPECT_NE(err({{"f2", 0.01}}).find("'f2' mimics 'f1': give the position of 'f1'"), std::string::npos);
  // f1 at 0.04 puts its mimic at 0.5 * 0.04 + 0.01 = 0.03: inside; the limits of f2 are checked too.
  EXPECT_EQ(err({{"f1", 0.04}}), "");
  std::string tight = with_hand();
  tight.replace(tight.rfind("upper=\"0.04\""), 13, "upper=\"0.02\"");
  EXPECT_NE(error_of(tight, "base", "tip", UrdfOptions{{{"f1", 0.04}}, true})
                .find("joint 'f2' at 0.03 m (mimic of 'f1' at 0.04: 0.5 * 0.04 + 0.01): outside its limits [0, 0.02]"),
            std::string::npos);
  // Left out, the fingers are not locked: naming one is refused.
  EXPECT_NE(error_of(with_hand(), "base", "tip", UrdfOptions{{{"f1", 0.0}}, false}).find("'f1' is not part of the model"),
            std::string::npos);
  // A default of 0 outside the limits says so.
  std::string raised = with_hand();
  raised.replace(raised.find("lower=\"0\""), 9, "lower=\"0.01\"");
  EXPECT_NE(error_of(raised, "base", "tip").find("joint 'f1' at 0 m (the default: give its position in locked)"),
            std::string::npos);
  // A joint whose type one number cannot lock, below the tip.
  EXPECT_NE(error_of(with_hand("planar"), "base", "tip").find("joint 'f1' is planar and off the chain"),
            std::string::npos);
}

TEST(Urdf, ATipNotBelowTheBaseNamesBothAndThePath) {
  const std::string xml = with_hand();
  EXPECT_NE(error_of(xml, "hand", "a").find("tip_link: 'a' is not below base_link 'hand': the path up from the tip, "
                                            "'a' -> 'base', ends at the root without passing it"),
            std::string::npos);
}

// root -t(revolute)-> torso -j1-> a -j2-> b: the arm from the torso, t locked,
// has the torques of the whole chain's joints j1, j2 with t at that position
// under the root's gravity.
TEST(Urdf, ABaseBelowTheRootTakesItsGravityFromTheRoot) {
  const std::string xml = robot(link("root", false) + link("torso") + link("a") + link("b") +
                                joint("t", "revolute", "root", "torso", "1 0 0") + joint("j1", "revolute", "torso", "a") +
                                joint("j2", "revolute", "a", "b", "0 0 1"));
  const ArmModel whole = load_urdf_string(xml, "root", "b");
  std::mt19937 rng(7);
  for (int s = 0; s < 10; ++s) {
    const Eigen::VectorXd q = test::random_q(whole, rng);
    const ArmModel arm = load_urdf_string(xml, "torso", "b", UrdfOptions{{{"t", q(0)}}, true});
    EXPECT_EQ(arm.extraction().root_link, "root");
    ASSERT_EQ(arm.extraction().locked_joints.size(), 1u);
    EXPECT_EQ(arm.extraction().locked_joints[0].position, q(0));
    VectorJ g_whole, g_arm;
    gravity(whole, q, g_whole);
    gravity(arm, q.tail(2), g_arm, root_gravity(arm));
    EXPECT_LT((g_arm - g_whole.tail(2)).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_GT((root_gravity(arm) - kStandardGravity).norm(), 1e-3);
    // The base's pose in the root frame: the torso's frame in the whole model's kinematics.
    const Pose torso = load_urdf_string(xml, "root", "torso").joint(0).placement;
    EXPECT_LT((arm.extraction().base_in_root.p - torso.p).norm(), 1e-15);
  }
  EXPECT_EQ(root_gravity(whole), kStandardGravity);
}

void expect_same(const ArmModel& a, const ArmModel& b) {
  ASSERT_EQ(a.dof(), b.dof());
  EXPECT_NEAR(a.total_mass(), b.total_mass(), 1e-12);
  for (int i = 0; i < a.dof(); ++i) {
    EXPECT_NEAR((a.joint(i).link.com - b.joint(i).link.com).norm(), 0, 1e-12);
    EXPECT_NEAR((a.joint(i).link.inertia - b.joint(i).link.inertia).cwiseAbs().maxCoeff(), 0, 1e-12);
    EXPECT_NEAR(a.joint(i).link.mass, b.joint(i).link.mass, 1e-12);
    // Everything URDF carries of a joint (<limit>, <dynamics>), not one coordinate.
    const JointLimits &la = a.joint(i).limits, &lb = b.joint(i).limits;
    EXPECT_EQ(la.lower, lb.lower) << i;
    EXPECT_EQ(la.upper, lb.upper) << i;
    EXPECT_EQ(la.velocity, lb.velocity) << i;
    EXPECT_EQ(la.torque_peak, lb.torque_peak) << i;
    EXPECT_EQ(a.joint(i).friction.viscous, b.joint(i).friction.viscous) << i;
    EXPECT_EQ(a.joint(i).friction.coulomb, b.joint(i).friction.coulomb) << i;
  }
  std::mt19937 rng(2);
  for (int s = 0; s < 100; ++s) {
    const Eigen::VectorXd q = test::random_q(a, rng);
    const Pose Ta = forward_kinematics(a, q), Tb = forward_kinematics(b, q);
    EXPECT_LT((Ta.p - Tb.p).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((Ta.R - Tb.R).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// ---- Hostile but well-formed inputs: each kind generated, not listed. ----

// `xml` refused with a ModelError whose message contains every one of `parts`.
void expect_refused(const std::string& xml, const std::string& base, const std::string& tip,
                    std::initializer_list<std::string> parts) {
  const std::string e = error_of(xml, base, tip);
  ASSERT_FALSE(e.empty()) << "accepted: " << xml.substr(0, 300);
  for (const std::string& p : parts) EXPECT_NE(e.find(p), std::string::npos) << e << "\n  lacks: " << p;
}

std::string fixed(const std::string& name, const std::string& parent, const std::string& child,
                  const std::string& xyz = "0.001 0 0") {
  return "<joint name=\"" + name + "\" type=\"fixed\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><origin xyz=\"" + xyz + "\"/></joint>";
}

std::string inertial_link(const std::string& name, const std::string& mass, const std::string& inertia,
                          const std::string& xyz = "0 0 0") {
  return "<link name=\"" + name + "\"><inertial><origin xyz=\"" + xyz + "\"/><mass value=\"" + mass +
         "\"/><inertia " + inertia + "/></inertial></link>";
}

TEST(UrdfHostile, CyclesOfEveryLengthAreRefusedNamingAJointAndALink) {
  // A chain base -> l0 -> ... and a ring c0 -> c1 -> ... -> c0 of n links
  // (no root: urdfdom accepts it), the tip in the ring or below it.
  for (int n : {1, 2, 3, 5, 40}) {
    std::string body = link("base", false) + link("l0") + joint("j0", "revolute", "base", "l0");
    for (int i = 0; i < n; ++i) {
      body += link("c" + std::to_string(i));
      body += joint("r" + std::to_string(i), i % 2 ? "fixed" : "revolute", "c" + std::to_string(i),
                    "c" + std::to_string((i + 1) % n));
    }
    body += link("below") + joint("jb", "revolute", "c0", "below");
    for (const std::string tip : {"c0", "below"}) expect_refused(robot(body), "base", tip, {"cycle", "joint 'r", "link 'c"});
    expect_refused(robot(body), "base", "l0", {"cycle"});  // even when the chain asked for avoids it
  }
  // A cycle through the root's subtree: a link that is the child of two joints.
  for (int n : {2, 3, 10}) {
    std::string body = link("base", false);
    for (int i = 0; i < n; ++i) body += link("a" + std::to_string(i));
    body += joint("j0", "revolute", "base", "a0");
    for (int i = 0; i + 1 < n; ++i)
      body += joint("j" + std::to_string(i + 1), "fixed", "a" + std::to_string(i), "a" + std::to_string(i + 1));
    body += joint("back", "revolute", "a" + std::to_string(n - 1), "a0");
    expect_refused(robot(body), "base", "a" + std::to_string(n - 1), {"link 'a0'", "child of two joints", "'back'"});
  }
}

TEST(UrdfHostile, DeepFixedChainsAreMergedWithoutRecursion) {
  // 30,000 fixed links hanging off a moving link (a recursion overflows the
  // stack), and 5,000 on the path to the tip (a quadratic walk takes minutes).
  constexpr int kDeep = 30000, kPath = 5000;
  const std::string I = R"(ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0")";
  std::string body = link("base", false) + link("a") + joint("j", "revolute", "base", "a");
  for (int i = 0; i < kDeep; ++i) {
    body += inertial_link("s" + std::to_string(i), "0.001", I);
    body += fixed("fs" + std::to_string(i), i ? "s" + std::to_string(i - 1) : "a", "s" + std::to_string(i));
  }
  for (int i = 0; i < kPath; ++i) {
    body += "<link name=\"p" + std::to_string(i) + "\"/>";
    body += fixed("fp" + std::to_string(i), i ? "p" + std::to_string(i - 1) : "a", "p" + std::to_string(i), "0 0 0.01");
  }
  const ArmModel m = load_urdf_string(robot(body), "base", "p" + std::to_string(kPath - 1));
  EXPECT_NEAR(m.total_mass(), 1.5 + kDeep * 0.001, 1e-9);
  EXPECT_NEAR(m.tip_placement().p.norm(), 0.01 * kPath, 1e-9);
}

TEST(UrdfHostile, DeepNestingIsRefusedBeforeParsing) {
  // Elements nested 100,000 deep in every form a start tag takes.
  const std::string opens[] = {"<a>", "<a x=\"/>\">", "<a x='>'>", "<_a\n>", "<\xc3\xa9>", "<\x7f>", "<a  b = \"1\" >"};
  for (const std::string& open : opens) {
    std::string xml = "<robot name=\"r\">";
    for (int i = 0; i < 100000; ++i) xml += open;
    expect_refused(xml, "a", "b", {"nested deeper than 100"});
  }
  // Comments, CDATA, declarations and empty-element tags do not nest: a
  // valid URDF with many of them, and an extension element 90 deep, loads.
  std::string extras = "<!-- <a><a><a> -->";
  for (int i = 0; i < 1000; ++i) extras += "<e/><![CDATA[<a><a>]]><?pi <a>?>";
  std::string ext;
  for (int i = 0; i < 90; ++i) ext += "<g x=\"<a>\">";
  for (int i = 0; i < 90; ++i) ext += "</g>";
  const std::string xml = three_link();
  EXPECT_EQ(load_urdf_string("<?xml version=\"1.0\"?>" + xml.substr(0, xml.size() - 8) + extras + ext + "</robot>",
                             "base", "tool").dof(), 2);
  // Tags the scan cannot delimit are refused with their offset.
  for (const std::string bad : {"<robot name=r>", "<robot name=\"r>", "<robot name>", "<robot n\"ame='r'>", "<robot"})
    expect_refused(bad + "</robot>", "a", "b", {"cannot parse", "offset"});
}

TEST(UrdfHostile, BytesThatAreNotUtf8TextAreRefusedWithTheirOffset) {
  const std::string xml = three_link();
  const std::string bads[] = {"\xff", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82", std::string(1, '\0')};
  for (const std::string& bad : bads) {
    for (size_t at : {size_t{0}, size_t{7}, xml.size() / 2, xml.size()}) {
      const std::string text = xml.substr(0, at) + bad + xml.substr(at);
      expect_refused(text, "base", "tool", {"offset " + std::to_string(at)});
    }
  }
}

TEST(UrdfHostile, EveryMergedOrLoadedInertialIsValidated) {
  const std::string good = R"(ixx="0.02" iyy="0.03" izz="0.015" ixy="0.001" ixz="0" iyz="0")";
  struct Bad {
    std::string mass, inertia, xyz, expect;
  };
  const Bad bads[] = {
      {"-1", good, "0 0 0", "mass"},
      {"0", good, "0 0 0", "mass"},
      {"nan", good, "0 0 0", ""},
      {"1e300", good, "0 0 0", "mass"},
      {"1e-9", good, "0 0 0", "mass"},
      {"1", R"(ixx="-0.02" iyy="0.03" izz="0.015" ixy="0" ixz="0" iyz="0")", "0 0 0", "positive definite"},
      {"1", R"(ixx="0.01" iyy="0.01" izz="0.01" ixy="0.02" ixz="0" iyz="0")", "0 0 0", "positive definite"},
      {"1", R"(ixx="0.01" iyy="0.01" izz="0.05" ixy="0" ixz="0" iyz="0")", "0 0 0", "triangle"},
      {"1", R"(ixx="1e300" iyy="1e300" izz="1e300" ixy="0" ixz="0" iyz="0")", "0 0 0", "principal moments"},
      {"1", R"(ixx="1e-20" iyy="1e-20" izz="1e-20" ixy="0" ixz="0" iyz="0")", "0 0 0", "principal moments"},
      {"1", good, "1e300 0 0", "|x| must be <= 1000 m"},
      {"1", good, "0 0 -2e3", "|z| must be <= 1000 m"},
  };
  for (const Bad& b : bads) {
    const std::string bad = inertial_link("bad", b.mass, b.inertia, b.xyz);
    // The bad link as a fixed side child, as a fixed child on the path, as
    // the tip, and as the moving link itself.
    const std::string side = robot(link("base", false) + link("a") + bad + link("tip", false) +
                                   joint("j", "revolute", "base", "a") + fixed("f", "a", "bad") + fixed("t", "a", "tip"));
    const std::string on_path = robot(link("base", false) + link("a") + bad + link("tip", false) +
                                      joint("j", "revolute", "base", "a") + fixed("f", "a", "bad") +
                                      fixed("t", "bad", "tip"));
    const std::string moving = robot(link("base", false) + bad + joint("j", "revolute", "base", "bad"));
    for (const auto& [xml, tip] : {std::pair{side, "tip"}, {on_path, "tip"}, {on_path, "bad"}, {moving, "bad"}})
      expect_refused(xml, "base", tip, {b.expect});
    // Where urdfdom itself parses the value (not "nan"), the message names the link.
    if (!b.expect.empty()) expect_refused(side, "base", "tip", {"link 'bad' <inertial>"});
  }
}

// What real files carry (the Panda's panda_link8, the TALOS wrist sensor):
// massless frames and point masses are parts of a body; the body is validated whole.
TEST(Urdf, PointMassesAndMasslessFramesArePartsOfABody) {
  const std::string zero = R"(ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0")";
  const std::string xml = robot(link("base", false) + inertial_link("a", "0", zero) + inertial_link("frame", "0", zero) +
                                inertial_link("point", "0.5", zero, "0.1 0 0") + link("heavy") +
                                joint("j", "revolute", "base", "a") + fixed("f", "a", "frame") +
                                fixed("p", "frame", "point", "0 0.2 0") + fixed("h", "a", "heavy"));
  const ArmModel m = load_urdf_string(xml, "base", "frame");
  EXPECT_DOUBLE_EQ(m.total_mass(), 2.0);
  // The point mass's first moment: 0.5 kg at (0.001, 0.2, 0) + (0.1, 0, 0) in a's frame (the body frame
  // is a's turned onto the joint axis: compare lengths); its inertia about the com is the parallel-axis term.
  const std::string without = robot(link("base", false) + inertial_link("a", "0", zero) + link("heavy") +
                                    joint("j", "revolute", "base", "a") + fixed("h", "a", "heavy"));
  const Inertial &b = m.joint(0).link, h = load_urdf_string(without, "base", "a").joint(0).link;
  EXPECT_NEAR((2.0 * b.com - 1.5 * h.com).norm(), 0.5 * Eigen::Vector3d(0.101, 0.2, 0).norm(), 1e-15);
  EXPECT_NEAR(combine(h, Inertial{0.5, (2.0 * b.com - 1.5 * h.com) / 0.5, Eigen::Matrix3d::Zero()}).inertia(0, 0),
              b.inertia(0, 0), 1e-15);
  // A point mass alone is no rigid body: the model refuses the body, naming the joint.
  const std::string alone = robot(link("base", false) + inertial_link("a", "0.5", zero) + joint("j", "revolute", "base", "a"));
  expect_refused(alone, "base", "a", {"joints[0] (j).link.inertia", "positive definite"});
  // A massless inertial with an inertia is no part either.
  const std::string good = R"(ixx="0.02" iyy="0.03" izz="0.015" ixy="0.001" ixz="0" iyz="0")";
  const std::string ghost = robot(link("base", false) + link("a") + inertial_link("g", "0", good) +
                                  joint("j", "revolute", "base", "a") + fixed("f", "a", "g"));
  expect_refused(ghost, "base", "a", {"link 'g' <inertial>.mass", "must be > 0"});
}

TEST(UrdfHostile, HugeOriginsAndLimitsAreRefusedNamingTheJoint) {
  const std::string xml = three_link();
  for (const std::string huge : {"1e300", "-1e300", "1e4", "1.0000001e3"}) {
    for (const std::string& form : {"xyz=\"" + huge + " 0 0\"", "xyz=\"0 0 " + huge + "\""}) {
      std::string moved = xml;
      const std::string j1_origin = "xyz=\"0.1 0 0.2\"";
      moved.replace(moved.find(j1_origin), j1_origin.size(), form);
      expect_refused(moved, "base", "tool", {"joint 'j1' origin xyz", "must be <= 1000 m"});
      std::string side = robot(link("base", false) + link("a") + link("s") + link("t", false) +
                               joint("j", "revolute", "base", "a") + fixed("fs", "a", "s", huge + " 0 0") +
                               fixed("ft", "a", "t"));
      expect_refused(side, "base", "t", {"joint 'fs' origin xyz"});
    }
    for (const std::string key : {"upper", "velocity", "effort"}) {
      std::string limited = xml;
      const size_t at = limited.find(key + "=\"");
      limited.replace(at, limited.find('"', at + key.size() + 2) + 1 - at, key + "=\"" + huge + "\"");
      if (huge[0] != '-' && std::stod(huge) > 1e8) expect_refused(limited, "base", "tool", {"the model's domain"});
    }
  }
  // A sum of allowed offsets beyond the domain: refused at model construction.
  std::string body = link("base", false) + link("a") + joint("j", "revolute", "base", "a");
  for (int i = 0; i < 3; ++i)
    body += "<link name=\"f" + std::to_string(i) + "\"/>" +
            fixed("g" + std::to_string(i), i ? "f" + std::to_string(i - 1) : "a", "f" + std::to_string(i), "900 0 0");
  expect_refused(robot(body), "base", "f2", {"tip_placement.p", "|x| must be <= 1000 m"});
}

TEST(UrdfHostile, DuplicateAndUnwritableNamesAreRefused) {
  // urdfdom refuses duplicate links and joints itself.
  expect_refused(robot(link("base", false) + link("a") + link("a") + joint("j", "revolute", "base", "a")), "base", "a",
                 {"not unique"});
  const std::string twice = robot(link("base", false) + link("a") + link("b") + joint("j", "revolute", "base", "a") +
                                  joint("j", "revolute", "a", "b"));
  expect_refused(twice, "base", "b", {"not unique"});
  // ArmModel refuses them for every other source (from_dh).
  const ArmModel& m = test::lwa3();
  std::vector<DHRow> dh(static_cast<size_t>(m.dof()), DHRow{0.1, 0.1, 0.3, 0.0});
  const auto from_dh_error = [&](std::vector<Joint> joints, const std::string& base, const std::string& tip) {
    try {
      ArmModel::from_dh("d", dh, std::move(joints), base, tip);
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  for (int i = 0; i < m.dof(); ++i)
    for (int k = 0; k < m.dof(); ++k) {
      if (i == k) continue;
      std::vector<Joint> js = m.joints();
      js[static_cast<size_t>(k)].name = js[static_cast<size_t>(i)].name;
      EXPECT_NE(from_dh_error(js, "base_link", "flange").find("duplicate joint name"), std::string::npos);
      js = m.joints();
      js[static_cast<size_t>(k)].link_name = js[static_cast<size_t>(i)].link_name;
      EXPECT_NE(from_dh_error(js, "base_link", "flange").find("duplicate link name"), std::string::npos);
    }
  for (int i = 0; i < m.dof(); ++i) {
    const std::string l = m.joint(i).link_name;
    EXPECT_NE(from_dh_error(m.joints(), l, "flange").find("duplicate link name"), std::string::npos);
    // A DH tip offset is off the last joint's axis: it cannot be that link's frame.
    EXPECT_NE(from_dh_error(m.joints(), "base_link", l).find("tip_link"), std::string::npos);
  }
  EXPECT_NE(from_dh_error(m.joints(), "same", "same").find("duplicate link name"), std::string::npos);
  for (const std::string bad : {std::string(), std::string("a\nb"), std::string("\t"), std::string("x\x7f"),
                                std::string("\xff"), std::string(1, '\0')}) {
    std::vector<Joint> js = m.joints();
    js[2].name = bad;
    EXPECT_NE(from_dh_error(js, "base_link", "flange").find("joints[2].name"), std::string::npos);
    js = m.joints();
    js[3].link_name = bad;
    EXPECT_NE(from_dh_error(js, "base_link", "flange").find("joints[3].link_name"), std::string::npos);
    EXPECT_NE(from_dh_error(m.joints(), bad, "flange").find("base_link"), std::string::npos);
  }
}

// The path of a file the test writes (and removes at the end of its scope).
struct TempFile {
  std::string path;
  explicit TempFile(const std::string& text, const std::string& name = "mobman_test.urdf")
      : path((std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + name)).string()) {
    std::ofstream(path, std::ios::binary) << text;
  }
  ~TempFile() { std::filesystem::remove(path); }
};

TEST(UrdfHostile, FilePathsAreHandledStrictly) {
  const auto file_error = [](const std::string& path) {
    try {
      load_urdf_file(path, "base", "tool");
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string dir = std::filesystem::temp_directory_path().string();
  EXPECT_NE(file_error(dir).find("'" + dir + "': is a directory"), std::string::npos) << file_error(dir);
  EXPECT_NE(file_error("/no/such/dir/x.urdf").find("No such file"), std::string::npos);
  const TempFile latin1(three_link().substr(0, 20) + "\xe9" + three_link().substr(20));
  EXPECT_NE(file_error(latin1.path).find(latin1.path + ": urdf: text: must be UTF-8 text, invalid byte 0xe9 at offset 20"),
            std::string::npos) << file_error(latin1.path);
  const TempFile empty("");
  EXPECT_NE(file_error(empty.path).find(empty.path), std::string::npos);
  const TempFile good(three_link());
  EXPECT_EQ(load_urdf_file(good.path, "base", "tool").dof(), 2);
  if (::geteuid() != 0) {  // root reads any file
    std::filesystem::permissions(good.path, std::filesystem::perms::none);
    EXPECT_NE(file_error(good.path).find("Permission denied"), std::string::npos);
  }
}

TEST(Urdf, ExportEscapesNamesAndAvoidsNameClashes) {
  std::mt19937 rng(7);
  const std::string names[] = {"a&b", "<l>", "q\"uote", "ap'os", "x > y", " sp ace ", "\xc3\xa9\xe2\x82\xac", "&amp;",
                               "flange_joint", "tip_joint"};
  const ArmModel r = test::random_chain(rng, 5);
  std::vector<Joint> js = r.joints();
  for (size_t i = 0; i < js.size(); ++i) {
    js[i].name = names[i] + "j";
    js[i].link_name = names[(i + 5) % 10] + "l";
  }
  js[4].name = "tip_joint";  // the name the exporter would give the fixed joint to "tip"
  const ArmModel m("r\"<&>'", "b&se", "tip", js, r.tip_placement());
  const ArmModel back = load_urdf_string(to_urdf(m), m.base_link(), m.tip_link());
  EXPECT_EQ(back.name(), m.name());
  for (int i = 0; i < m.dof(); ++i) {
    EXPECT_EQ(back.joint(i).name, m.joint(i).name);
    EXPECT_EQ(back.joint(i).link_name, m.joint(i).link_name);
  }
}

TEST(Urdf, SubChainEndingAtAMovingLinkRoundTrips) {
  for (int n = 1; n <= test::lwa3().dof(); ++n) {
    const std::string tip = test::lwa3().joint(n - 1).link_name;
    const ArmModel sub = load_urdf_file(MOBMAN_LWA3_URDF, "base_link", tip);
    const ArmModel back = load_urdf_string(to_urdf(sub), "base_link", tip);
    EXPECT_EQ(back.tip_link(), tip);
    expect_same(sub, back);
  }
}

TEST(Urdf, RoundTrips) {
  const ArmModel& m = test::lwa3();
  expect_same(m, load_urdf_string(to_urdf(m), m.base_link(), m.tip_link()));
  // With <dynamics>: distinct viscous and Coulomb friction per joint (the
  // static friction is the Coulomb friction, all that URDF can say).
  std::vector<Joint> js = m.joints();
  for (size_t i = 0; i < js.size(); ++i) {
    js[i].friction.viscous = 0.1 + 0.3 * static_cast<double>(i);
    js[i].friction.coulomb = js[i].friction.static_friction = 0.05 * static_cast<double>(i + 1);
  }
  const ArmModel f(m.name(), m.base_link(), m.tip_link(), js, m.tip_placement());
  expect_same(f, load_urdf_string(to_urdf(f), f.base_link(), f.tip_link()));
  std::mt19937 rng(4);
  for (int s = 0; s < 20; ++s) {
    const ArmModel r = test::random_chain(rng, 1 + s % kMaxDof);
    expect_same(r, load_urdf_string(to_urdf(r), r.base_link(), r.tip_link()));
  }
}

// Placements near the rpy singularity (pitch = +-pi/2, Baxter's wrist is 1e-11 from it) keep every digit.
TEST(Urdf, PlacementsNearPitchNinetyDegreesRoundTrip) {
  std::mt19937 rng(5);
  for (double eps : {0.0, 1e-13, 1e-11, 1e-8, 1e-5}) {
    for (double sign : {1.0, -1.0}) {
      std::vector<Joint> js = test::random_chain(rng, 4).joints();
      for (size_t i = 0; i < js.size(); ++i)
        js[i].placement.R = (Eigen::AngleAxisd(0.3 * static_cast<double>(i) - 0.5, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(sign * (M_PI / 2 - eps), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(1.1 - 0.4 * static_cast<double>(i), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
      const ArmModel m("r", "base", "tip", js, Pose{});
      const ArmModel back = load_urdf_string(to_urdf(m), "base", "tip");
      for (int i = 0; i < m.dof(); ++i)
        EXPECT_LT((back.joint(i).placement.R - m.joint(i).placement.R).cwiseAbs().maxCoeff(), 1e-15)
            << "eps " << eps << " joint " << i;
    }
  }
}

}  // namespace
}  // namespace mobman
