// ArmModel validation and the packaged LWA3 data.
#include <gtest/gtest.h>

#include <functional>

#include "mobman/kinematics/center_of_mass.hpp"
#include "mobman/model/model_domain.hpp"
#include "test_support.hpp"

namespace mobman {
namespace {

Joint valid_joint() {
  Joint j;
  j.name = "j";
  j.link_name = "l";
  j.link = solid_cylinder(1.0, 0.1, 0.1, Eigen::Vector3d::Zero());
  j.limits.lower = -1;
  j.limits.upper = 1;
  return j;
}

// Two valid joints with distinct names.
std::vector<Joint> two_joints() {
  std::vector<Joint> js{valid_joint(), valid_joint()};
  js[1].name = "k";
  js[1].link_name = "m";
  return js;
}

std::string error_of(const std::vector<Joint>& joints) {
  try {
    ArmModel("m", "b", "t", joints, Pose{});
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(ArmModel, Lwa3FlangeAtZero) {
  const Pose T = forward_kinematics(test::lwa3(), Eigen::VectorXd::Zero(7));
  EXPECT_NEAR(T.p.x(), 0.0, 1e-15);
  EXPECT_NEAR(T.p.y(), 0.0, 1e-15);
  EXPECT_NEAR(T.p.z(), 1.2902, 1e-15);
  EXPECT_TRUE(T.R.isApprox(Eigen::Matrix3d::Identity(), 1e-15));
  EXPECT_EQ(test::lwa3().dof(), 7);
}

TEST(ArmModel, Lwa3MassAndCentreOfMass) {
  const ArmModel& m = test::lwa3();
  // Tables 2.5 + 2.7: 14.6 kg of motors and 3.313 kg of connectors.
  EXPECT_NEAR(m.total_mass(), 17.913, 1e-12);
  // Stretched upright, (3.15): sum of m_i z_i over the mass, by hand.
  const double masses[] = {4.235, 4.236, 2.576, 2.471, 1.620, 1.502, 1.273};
  const double z[] = {0.1841, 0.3, 0.3 + 0.161, 0.628, 0.628 + 0.1255, 0.9045, 0.9045 + 0.0432};
  double mz = 0.0;
  for (int i = 0; i < 7; ++i) mz += masses[i] * z[i];
  const Eigen::Vector3d c = center_of_mass(m, Eigen::VectorXd::Zero(7));
  EXPECT_NEAR(c.z(), mz / 17.913, 1e-12);
  EXPECT_NEAR(c.head<2>().norm(), 0.0, 1e-15);
}

TEST(ArmModel, RefusesBadFields) {
  auto with = [](auto mutate) {
    Joint j = valid_joint();
    mutate(j);
    return error_of({j});
  };
  EXPECT_NE(with([](Joint& j) { j.link.mass = -1; }).find("link.mass"), std::string::npos);
  EXPECT_NE(with([](Joint& j) { j.link.mass = NAN; }).find("mass"), std::string::npos);
  EXPECT_NE(with([](Joint& j) { j.link.com.x() = INFINITY; }).find("com"), std::string::npos);
  EXPECT_NE(with([](Joint& j) { j.link.inertia(0, 0) = -1; }).find("positive definite"), std::string::npos);
  EXPECT_NE(with([](Joint& j) { j.link.inertia = Eigen::Vector3d(1, 1, 3).asDiagonal(); }).find("triangle"),
            std::string::npos);
  EXPECT_NE(with([](Joint& j) { j.link.inertia(0, 1) = 0.001; }).find("symmetric"), std::string::npos);
  EXPECT_NE(with([](Joint& j) { j.limits.lower = 2; }).find("lower"), std::string::npos);
  EXPECT_NE(with([](Joint& j) { j.limits.velocity = 0; }).find("velocity"), std::string::npos);
  EXPECT_NE(with([](Joint& j) { j.limits.torque_nominal = 5, j.limits.torque_peak = 4; }).find("torque_nominal"),
            std::string::npos);
  EXPECT_NE(with([](Joint& j) { j.placement.R(0, 0) = 2; }).find("rotation"), std::string::npos);
  EXPECT_NE(error_of({}).find("at least one joint"), std::string::npos);
  EXPECT_NE(error_of(std::vector<Joint>(kMaxDof + 1, valid_joint())).find("at most"), std::string::npos);
  EXPECT_EQ(error_of({valid_joint()}), "");
}

// Every bound of model_domain.hpp: a value just inside is accepted, just
// outside refused with a message stating the bound; +inf where "unknown" is allowed.
TEST(ArmModel, RefusesValuesOutsideTheNumericDomain) {
  namespace d = model_domain;
  struct Case {
    const char* field;
    double bound;
    std::function<void(Joint&, double)> set;
    bool inf_ok;
  };
  const Case cases[] = {
      {"placement", d::kLength, [](Joint& j, double v) { j.placement.p.y() = v; }, false},
      {"link.com", d::kLength, [](Joint& j, double v) { j.link.com.z() = -v; }, false},
      {"link.mass", d::kMassMax, [](Joint& j, double v) { j.link.mass = v, j.link.inertia *= v; }, false},
      {"link.inertia", d::kInertiaMax, [](Joint& j, double v) { j.link.inertia = Eigen::Vector3d(v, v, v).asDiagonal(); },
       false},
      {"limits.upper", d::kPosition, [](Joint& j, double v) { j.limits.upper = v; }, true},
      {"limits.lower", d::kPosition, [](Joint& j, double v) { j.limits.lower = -v; }, true},
      {"limits.velocity", d::kVelocity, [](Joint& j, double v) { j.limits.velocity = v; }, true},
      {"limits.acceleration", d::kAcceleration, [](Joint& j, double v) { j.limits.acceleration = v; }, true},
      {"limits.torque_", d::kTorque, [](Joint& j, double v) { j.limits.torque_peak = j.limits.torque_nominal = v; }, true},
      {"friction.viscous", d::kViscous, [](Joint& j, double v) { j.friction.viscous = v; }, false},
      {"friction.coulomb", d::kTorque, [](Joint& j, double v) { j.friction.coulomb = j.friction.static_friction = v; },
       false},
      {"friction.stribeck_velocity", d::kVelocity, [](Joint& j, double v) { j.friction.stribeck_velocity = v; }, false},
      {"friction.smoothing_velocity", d::kVelocity, [](Joint& j, double v) { j.friction.smoothing_velocity = v; },
       false},
  };
  for (const Case& c : cases) {
    for (double v : {c.bound, c.bound * (1 + 1e-9), 1e300, double(INFINITY)}) {
      Joint j = valid_joint();
      c.set(j, v);
      const std::string e = error_of({j});
      if (v == c.bound || (std::isinf(v) && c.inf_ok)) {
        EXPECT_EQ(e, "") << c.field << " = " << v;
      } else {
        EXPECT_NE(e.find(c.field), std::string::npos) << e;
        if (std::isfinite(v)) EXPECT_NE(e.find(format_value(c.bound)), std::string::npos) << e;
      }
    }
  }
  // The lower bounds: tiny masses and principal moments.
  Joint j = valid_joint();
  j.link.mass = d::kMassMin / 2;
  EXPECT_NE(error_of({j}).find("link.mass: must be within [1e-06, 1000000] kg"), std::string::npos) << error_of({j});
  j = valid_joint();
  j.link.inertia = Eigen::Vector3d(1, 1, 1).asDiagonal() * (d::kInertiaMin / 2);
  EXPECT_NE(error_of({j}).find("principal moments must be within [1e-12"), std::string::npos);
  // DH rows.
  for (const DHRow& row : {DHRow{2e3, 0, 0, 0}, DHRow{0, -2e3, 0, 0}, DHRow{0, 0, 1e300, 0}, DHRow{0, 0, 0, -2e3}})
    EXPECT_THROW(ArmModel::from_dh("m", {row}, {valid_joint()}), ModelError);
}

TEST(ArmModel, DhTableNeedsOneRowPerJoint) {
  EXPECT_THROW(ArmModel::from_dh("m", {DHRow{}}, {valid_joint(), valid_joint()}), ModelError);
  EXPECT_THROW(ArmModel::from_dh("m", {DHRow{NAN, 0, 0, 0}}, {valid_joint()}), ModelError);
}

TEST(ArmModel, DhThetaOffsetShiftsTheJoint) {
  const double off = 0.3;
  const ArmModel a = ArmModel::from_dh("m", {DHRow{0.1, 0.2, 0.5, off}, DHRow{0.3, 0.1, -0.4, 0.0}}, two_joints());
  const ArmModel b = ArmModel::from_dh("m", {DHRow{0.1, 0.2, 0.5, 0.0}, DHRow{0.3, 0.1, -0.4, 0.0}}, two_joints());
  const Eigen::Vector2d q(0.7, -0.2);
  const Pose Ta = forward_kinematics(a, q), Tb = forward_kinematics(b, q + Eigen::Vector2d(off, 0));
  EXPECT_TRUE(Ta.R.isApprox(Tb.R, 1e-14));
  EXPECT_TRUE(Ta.p.isApprox(Tb.p, 1e-14));
}

TEST(Inertial, CombineAndTransformKeepTheBody) {
  std::mt19937 rng(1);
  const Inertial a = solid_cylinder(2.0, 0.1, 0.3, Eigen::Vector3d(0.1, 0, 0));
  const Inertial b = solid_cylinder(1.0, 0.2, 0.1, Eigen::Vector3d(0, 0.2, 0.1));
  const Pose X = test::random_pose(rng);
  // Transforming the sum equals summing the transformed parts.
  const Inertial s1 = transform(combine(a, b), X), s2 = combine(transform(a, X), transform(b, X));
  EXPECT_NEAR(s1.mass, 3.0, 1e-15);
  EXPECT_TRUE(s1.com.isApprox(s2.com, 1e-14));
  EXPECT_TRUE(s1.inertia.isApprox(s2.inertia, 1e-14));
  EXPECT_NO_THROW(validate_inertial(s1, "s1"));
}

}  // namespace
}  // namespace mobman
