// URDF loading, refusal of what is not a serial revolute chain, round trip.
#include <gtest/gtest.h>

#include "mobman/kinematics/forward_kinematics.hpp"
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
  const std::string branch = robot(link("base", false) + link("a") + link("b") + link("c") +
                                   joint("j1", "revolute", "base", "a") + joint("j2", "revolute", "a", "b") +
                                   joint("j3", "revolute", "a", "c"));
  EXPECT_NE(error_of(branch, "base", "b").find("side branch"), std::string::npos);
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

void expect_same(const ArmModel& a, const ArmModel& b) {
  ASSERT_EQ(a.dof(), b.dof());
  EXPECT_NEAR(a.total_mass(), b.total_mass(), 1e-12);
  for (int i = 0; i < a.dof(); ++i) {
    EXPECT_NEAR((a.joint(i).link.com - b.joint(i).link.com).norm(), 0, 1e-12);
    EXPECT_NEAR((a.joint(i).link.inertia - b.joint(i).link.inertia).cwiseAbs().maxCoeff(), 0, 1e-12);
    EXPECT_EQ(a.joint(i).limits.lower, b.joint(i).limits.lower);
  }
  std::mt19937 rng(2);
  for (int s = 0; s < 100; ++s) {
    const Eigen::VectorXd q = test::random_q(a, rng);
    const Pose Ta = forward_kinematics(a, q), Tb = forward_kinematics(b, q);
    EXPECT_LT((Ta.p - Tb.p).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((Ta.R - Tb.R).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Urdf, RoundTrips) {
  const ArmModel& m = test::lwa3();
  expect_same(m, load_urdf_string(to_urdf(m), m.base_link(), m.tip_link()));
  std::mt19937 rng(4);
  for (int s = 0; s < 20; ++s) {
    const ArmModel r = test::random_chain(rng, 1 + s % kMaxDof);
    expect_same(r, load_urdf_string(to_urdf(r), r.base_link(), r.tip_link()));
  }
}

}  // namespace
}  // namespace mobman
