// URDF loading, refusal of what is not a serial revolute chain, round trip.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace mobman
