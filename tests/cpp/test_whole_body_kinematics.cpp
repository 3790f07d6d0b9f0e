// Whole-body kinematics of the mobile manipulator against finite differences
// of its forward kinematics and closed-form cases; allocation-free kernels;
// refused models. (Pinocchio on the exported URDF is the oracle of
// tests/python/test_mobile_manipulator.py.)
#include <gtest/gtest.h>

#include <random>

#include "alloc_counter.hpp"
#include "mobman/io/number_table.hpp"
#include "mobman/kinematics/jacobian.hpp"
#include "mobman/kinematics/manipulability.hpp"
#include "mobman/kinematics/whole_body_forward_kinematics.hpp"
#include "mobman/kinematics/whole_body_jacobian.hpp"
#include "test_support.hpp"

namespace mobman {
namespace {

using test::refusal;

std::string data_file(const std::string& name) {
  std::string p = MOBMAN_LWA3_URDF;
  return p.substr(0, p.find_last_of('/') + 1) + name;
}

BaseParams rmp400(double x_icr) {
  BaseParams p = load_base_params(data_file("rmp400.toml"));
  p.x_icr = x_icr;
  return p;
}

MobileManipulator robot(const ArmModel& arm, const Pose& mount, double x_icr = 0.0) {
  return MobileManipulator(arm, rmp400(x_icr), BaseBody{0.3, 10.0, 12.0}, mount, WholeBodyLimits{1.5, 1.5, 30.0});
}

Eigen::VectorXd random_configuration(const MobileManipulator& mm, std::mt19937& rng) {
  Eigen::VectorXd q(mm.configuration_size());
  q << test::random_vector(3, rng, 2.0), test::random_q(mm.arm(), rng);
  return q;
}

// The world twist of the end-effector from a pose difference (small step).
Vector6d twist_between(const Pose& a, const Pose& b, double h) {
  const Eigen::AngleAxisd d(b.R * a.R.transpose());
  Vector6d t;
  t << (b.p - a.p) / h, d.angle() * d.axis() / h;
  return t;
}

// Moves q along q' = S(beta) eta for time h (RK4 of the base's kinematics).
Eigen::VectorXd advance(const MobileManipulator& mm, const Eigen::VectorXd& q, const Eigen::VectorXd& eta, double h) {
  const auto rate = [&](const Eigen::VectorXd& x) {
    WholeBodyConfiguration r;
    configuration_rate(mm, x, eta, r);
    return Eigen::VectorXd(r);
  };
  const Eigen::VectorXd k1 = rate(q), k2 = rate(q + h / 2 * k1), k3 = rate(q + h / 2 * k2), k4 = rate(q + h * k3);
  return q + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

TEST(WholeBodyKinematics, BaseAtTheOriginIsTheMountedArm) {
  std::mt19937 rng(1);
  const Pose mount = test::random_pose(rng);
  const MobileManipulator mm = robot(test::lwa3(), mount);
  Eigen::VectorXd q(10);
  q << 0, 0, 0, test::random_q(mm.arm(), rng);
  const Pose T = whole_body_forward_kinematics(mm, q);
  const Pose expected = mount * forward_kinematics(mm.arm(), q.tail(7));
  EXPECT_LT((T.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-14);
  // Turning the base by beta about the world z axis at (x, y) turns the end-effector with it.
  q.head<3>() << 0.4, -1.2, 0.7;
  const Pose moved = whole_body_forward_kinematics(mm, q);
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((moved.p - (Rz * expected.p + Eigen::Vector3d(0.4, -1.2, 0))).norm(), 1e-14);
  EXPECT_LT((moved.R - Rz * expected.R).norm(), 1e-14);
}

TEST(WholeBodyKinematics, TaskVectorIsRollPitchYaw) {
  const double roll = 0.3, pitch = -0.5, yaw = 2.9;
  Pose T;
  T.R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
  T.p << 1, 2, 3;
  const Vector6d xi = task_vector(T);
  EXPECT_NEAR(xi(3), roll, 1e-15);
  EXPECT_NEAR(xi(4), pitch, 1e-15);
  EXPECT_NEAR(xi(5), yaw, 1e-15);
  EXPECT_EQ(xi.head<3>(), T.p);
}

class WholeBodyJacobianTest : public ::testing::TestWithParam<double> {};  // x_ICR

TEST_P(WholeBodyJacobianTest, MatchesTheMotionOfTheForwardKinematics) {
  std::mt19937 rng(2);
  const MobileManipulator mm = robot(test::lwa3(), test::random_pose(rng), GetParam());
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = random_configuration(mm, rng), eta = test::random_vector(9, rng, 1.0);
    WholeBodyJacobian Jn;
    whole_body_jacobian(mm, q, Jn);
    // Central difference of the pose along the nonholonomic motion q(t), q' = S eta.
    const double h = 1e-5;
    const Vector6d fd = twist_between(whole_body_forward_kinematics(mm, advance(mm, q, eta, -h)),
                                      whole_body_forward_kinematics(mm, advance(mm, q, eta, h)), 2 * h);
    EXPECT_LT((Jn * eta - fd).cwiseAbs().maxCoeff(), 1e-8) << "trial " << trial;
    // J_n = J blkdiag(S, I).
    HolonomicJacobian J;
    holonomic_jacobian(mm, q, J);
    WholeBodyConfiguration q_dot;
    configuration_rate(mm, q, eta, q_dot);
    EXPECT_LT((J * q_dot - Jn * eta).cwiseAbs().maxCoeff(), 1e-13);
  }
}

TEST_P(WholeBodyJacobianTest, DerivativeTimesVelocityMatchesTheChangeOfTheTwist) {
  std::mt19937 rng(3);
  const MobileManipulator mm = robot(test::lwa3(), test::random_pose(rng), GetParam());
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = random_configuration(mm, rng), eta = test::random_vector(9, rng, 1.0);
    const double h = 1e-5;
    WholeBodyJacobian Jp, Jm;
    whole_body_jacobian(mm, advance(mm, q, eta, h), Jp);
    whole_body_jacobian(mm, advance(mm, q, eta, -h), Jm);
    const Vector6d fd = (Jp - Jm) * eta / (2 * h);
    const Vector6d a = whole_body_jacobian_derivative_times_velocity(mm, q, eta);
    EXPECT_LT((a - fd).cwiseAbs().maxCoeff(), 1e-7 * (1 + fd.norm())) << "trial " << trial;
  }
}

TEST_P(WholeBodyJacobianTest, OnePassGivesTheSameJacobianAndTheForwardKinematics) {
  std::mt19937 rng(6);
  const MobileManipulator mm = robot(test::lwa3(), test::random_pose(rng), GetParam());
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q = random_configuration(mm, rng);
    q(2) += 40.0 * (trial % 3 - 1);  // headings beyond the fast sine's range too
    WholeBodyJacobian Jn, Jn_one_pass;
    Pose T;
    whole_body_jacobian(mm, q, Jn);
    whole_body_jacobian(mm, q, Jn_one_pass, T);
    EXPECT_EQ(Jn_one_pass, Jn) << "trial " << trial;
    EXPECT_LT((T.matrix() - whole_body_forward_kinematics(mm, q).matrix()).cwiseAbs().maxCoeff(), 1e-15)
        << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(XIcr, WholeBodyJacobianTest, ::testing::Values(0.0, 0.12, -0.2));

TEST(WholeBodyKinematics, ConfigurationRateIsTheSkidSteerMap) {
  const MobileManipulator mm = robot(test::lwa3(), Pose{}, 0.1);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(10), eta = Eigen::VectorXd::Zero(9);
  q(2) = 0.5;
  eta(0) = 2.0;  // v
  eta(1) = 3.0;  // omega
  eta(8) = -1.0;
  WholeBodyConfiguration r;
  configuration_rate(mm, q, eta, r);
  // lateral body velocity -x_ICR omega = -0.3: world velocity R(beta) [2, -0.3].
  EXPECT_NEAR(r(0), 2.0 * std::cos(0.5) + 0.3 * std::sin(0.5), 1e-15);
  EXPECT_NEAR(r(1), 2.0 * std::sin(0.5) - 0.3 * std::cos(0.5), 1e-15);
  EXPECT_EQ(r(2), 3.0);
  EXPECT_EQ(r(9), -1.0);
}

TEST(Manipulability, IsSqrtDetOfJJtAndItsGradientMatchesFiniteDifferences) {
  std::mt19937 rng(4);
  for (const ArmModel& arm : {test::lwa3(), test::random_chain(rng, 5), test::random_chain(rng, 8)}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = test::random_q(arm, rng);
      Jacobian J;
      jacobian(arm, q, J);
      const double expected = arm.dof() >= 6 ? std::sqrt((J * J.transpose()).determinant())
                                             : std::sqrt((J.transpose() * J).determinant());
      VectorJ g;
      const double w = manipulability_gradient(arm, q, g);
      EXPECT_NEAR(w, expected, 1e-12 * (1 + expected));
      EXPECT_EQ(w, manipulability(arm, q));
      // From the Jacobian in another frame (both row blocks rotated, as J_n's arm columns are in the
      // world): the same w and gradient.
      const Eigen::Matrix3d R = rotation_from_roll_pitch_yaw(Eigen::Vector3d(0.3, -1.1, 2.0));
      Jacobian Jr = J;
      Jr.topRows<3>() = R * J.topRows<3>();
      Jr.bottomRows<3>() = R * J.bottomRows<3>();
      VectorJ gr;
      EXPECT_NEAR(manipulability_gradient(Jr, gr), w, 1e-12 * (1 + w));
      EXPECT_LT((gr - g).cwiseAbs().maxCoeff(), 1e-12 * (1 + g.cwiseAbs().maxCoeff()));
      for (int i = 0; i < arm.dof(); ++i) {
        const double h = 1e-6;
        Eigen::VectorXd qp = q, qm = q;
        qp(i) += h;
        qm(i) -= h;
        EXPECT_NEAR(g(i), (manipulability(arm, qp) - manipulability(arm, qm)) / (2 * h), 1e-7 * (1 + std::abs(w)))
            << "dof " << arm.dof() << " joint " << i;
      }
    }
  }
}

TEST(WholeBodyKinematics, KernelsDoNotAllocate) {
  std::mt19937 rng(5);
  const MobileManipulator mm = robot(test::lwa3(), test::random_pose(rng), 0.1);
  const Eigen::VectorXd q = random_configuration(mm, rng), eta = test::random_vector(9, rng, 1.0);
  WholeBodyJacobian Jn;
  HolonomicJacobian J;
  WholeBodyConfiguration r;
  VectorJ g;
  double sink = 0;
  const std::size_t n = test::allocations_during([&] {
    sink += whole_body_forward_kinematics(mm, q).p.x() + task_vector(whole_body_forward_kinematics(mm, q))(3);
    whole_body_jacobian(mm, q, Jn);
    Pose T;
    whole_body_jacobian(mm, q, Jn, T);
    sink += T.p.x();
    holonomic_jacobian(mm, q, J);
    sink += whole_body_jacobian_derivative_times_velocity(mm, q, eta)(0);
    configuration_rate(mm, q, eta, r);
    sink += manipulability(mm.arm(), q.tail(7)) + manipulability_gradient(mm.arm(), q.tail(7), g);
  });
  EXPECT_EQ(n, 0u);
  EXPECT_TRUE(std::isfinite(sink));
}


TEST(MobileManipulator, RefusesABadMountLimitsOrBaseLinkNamingTheField) {
  Pose bad_mount;
  bad_mount.R(0, 1) = 0.5;
  EXPECT_NE(refusal([&] { robot(test::lwa3(), bad_mount); }).find("mount.rotation"), std::string::npos);
  Pose far;
  far.p.x() = 1e9;
  EXPECT_NE(refusal([&] { robot(test::lwa3(), far); }).find("mount.p"), std::string::npos);
  EXPECT_NE(refusal([&] {
              MobileManipulator(test::lwa3(), rmp400(0), BaseBody{0.3, 10, 12}, Pose{}, WholeBodyLimits{-1, 1, 1});
            }).find("limits.base_speed"),
            std::string::npos);
  EXPECT_NE(refusal([&] {
              MobileManipulator(test::lwa3(), rmp400(0), BaseBody{0.3, kUnset, 12}, Pose{}, WholeBodyLimits{1, 1, 1});
            }).find("base_body.roll_inertia"),
            std::string::npos);
  EXPECT_NE(refusal([&] {
              MobileManipulator(test::lwa3(), rmp400(0), BaseBody{0.3, 10, 12}, Pose{}, WholeBodyLimits{1, 1, 1},
                                "mm", test::lwa3().base_link());
            }).find("base_link"),
            std::string::npos);
}

}  // namespace
}  // namespace mobman
