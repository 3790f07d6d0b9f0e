// Whole-body redundancy resolution (control/whole_body/): every resolver
// realises the task velocity (J_n eta = nu) where the limits allow, its
// null-space step raises the secondary objective, the qp keeps its
// constraints, singular tasks give no NaN, step() does not allocate, and bad
// options are refused by name. The objective's gradient, the heading and
// clearance rows are checked against finite differences along the
// nonholonomic motion, the null-space basis against J_n itself.
#include <gtest/gtest.h>

#include <random>

#include "alloc_counter.hpp"
#include "mobman/base/skid_steer_kinematics.hpp"
#include "mobman/control/whole_body/pose_error.hpp"
#include "mobman/control/whole_body/whole_body_resolver.hpp"
#include "mobman/io/number_table.hpp"
#include "mobman/kinematics/null_space.hpp"
#include "mobman/kinematics/whole_body_forward_kinematics.hpp"
#include "mobman/kinematics/whole_body_jacobian.hpp"
#include "test_support.hpp"
#include "whole_body_fixtures.hpp"

namespace mobman {
namespace {

using test::lwa3_rmp400;
using test::refusal;
using test::resolver_options;

constexpr ResolverKind kAll[] = {ResolverKind::kPinv,     ResolverKind::kWpinv,          ResolverKind::kDls,
                                 ResolverKind::kPriority, ResolverKind::kReducedGradient, ResolverKind::kProjectedGradient,
                                 ResolverKind::kQp};

// A configuration away from the joint limits and singularities.
Eigen::VectorXd random_configuration(const MobileManipulator& mm, std::mt19937& rng) {
  Eigen::VectorXd q(10);
  q << test::random_vector(3, rng, 1.0), 0.6 * test::random_q(mm.arm(), rng);
  q(4) = 0.6 + 0.4 * std::uniform_real_distribution<>(0, 1)(rng);  // elbow bent
  q(6) = -0.8 - 0.4 * std::uniform_real_distribution<>(0, 1)(rng);
  return q;
}

Eigen::VectorXd advance(const MobileManipulator& mm, const Eigen::VectorXd& q, const Eigen::VectorXd& eta, double h) {
  WholeBodyConfiguration r1, r2;
  configuration_rate(mm, q, eta, r1);
  configuration_rate(mm, q + 0.5 * h * Eigen::VectorXd(r1), eta, r2);  // midpoint: O(h^3), enough for h = 1e-6
  return q + h * Eigen::VectorXd(r2);
}

double objective(const MobileManipulator& mm, const SecondaryObjectiveOptions& o, const Eigen::VectorXd& q) {
  WholeBodyJacobian Jn;
  Pose end_effector;
  whole_body_jacobian(mm, q, Jn, end_effector);
  WholeBodyInputs g;
  return secondary_objective(mm, o, q, end_effector.p, Jn, g);
}

TEST(NullSpace, BasisIsOrthonormalAndAnnihilatedByTheJacobian) {
  const MobileManipulator mm = lwa3_rmp400();
  std::mt19937 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = random_configuration(mm, rng);
    WholeBodyJacobian Jn;
    whole_body_jacobian(mm, q, Jn);
    WholeBodyMatrix N;
    EXPECT_EQ(null_space_basis(Jn, N), 6);
    ASSERT_EQ(N.cols(), 3);
    EXPECT_LT((Jn * N).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((N.transpose() * N - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-13);
    // Any eta in its span leaves the end-effector still.
    const Eigen::Vector3d c = test::random_vector(3, rng, 1.0);
    EXPECT_LT((Jn * (N * c)).norm(), 1e-13);
  }
}

TEST(NullSpace, SingularJacobianHasALargerNullSpace) {
  WholeBodyJacobian J = WholeBodyJacobian::Zero(6, 9);
  J.leftCols<5>().topRows<5>().setIdentity();  // rank 5
  WholeBodyMatrix N;
  EXPECT_EQ(null_space_basis(J, N), 5);
  EXPECT_EQ(N.cols(), 4);
  EXPECT_LT((J * N).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(SecondaryObjective, GradientIsTheRateOfTheObjectiveAlongTheMotion) {
  const MobileManipulator mm = lwa3_rmp400();
  const SecondaryObjectiveOptions o = resolver_options().objective;
  std::mt19937 rng(2);
  int near_obstacle = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q = random_configuration(mm, rng);
    if (trial % 2) q.head<2>() << 1.5 + 1.1 * std::cos(trial), 0.8 + 1.1 * std::sin(trial);  // inside d_0
    WholeBodyJacobian Jn;
    whole_body_jacobian(mm, q, Jn);
    WholeBodyInputs g;
    secondary_objective(mm, o, q, whole_body_forward_kinematics(mm, q).p, Jn, g);
    const Eigen::VectorXd eta = test::random_vector(9, rng, 1.0);
    const double h = 1e-6;
    const double fd = (objective(mm, o, advance(mm, q, eta, h)) - objective(mm, o, advance(mm, q, eta, -h))) / (2 * h);
    EXPECT_NEAR(g.dot(eta), fd, 1e-6 * (1 + std::abs(fd))) << "trial " << trial;
    WholeBodyRow row;
    near_obstacle += obstacle_clearance(mm, o.obstacle(0), o.base_radius, q, row) < o.obstacle_influence;
  }
  EXPECT_GT(near_obstacle, 50);  // the clearance term was exercised
}

TEST(SecondaryObjective, HeadingAndClearanceRowsAreTheirRates) {
  const MobileManipulator mm = lwa3_rmp400();
  const SecondaryObjectiveOptions o = resolver_options().objective;
  std::mt19937 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = random_configuration(mm, rng), eta = test::random_vector(9, rng, 1.0);
    const double h = 1e-6;
    const auto heading = [&](const Eigen::VectorXd& x) {
      WholeBodyJacobian J;
      whole_body_jacobian(mm, x, J);
      WholeBodyRow r;
      return heading_angle(mm, x, whole_body_forward_kinematics(mm, x).p, J, r);
    };
    const auto clearance = [&](const Eigen::VectorXd& x) {
      WholeBodyRow r;
      return obstacle_clearance(mm, o.obstacle(0), o.base_radius, x, r);
    };
    WholeBodyJacobian Jn;
    whole_body_jacobian(mm, q, Jn);
    WholeBodyRow row;
    const double phi = heading_angle(mm, q, whole_body_forward_kinematics(mm, q).p, Jn, row);
    // phi is the angle from B's x axis to the end-effector, seen from B's origin.
    const Eigen::Vector3d p = whole_body_forward_kinematics(mm, q).p;
    const Eigen::Vector2d r_B = Eigen::Rotation2Dd(-q(2)) * Eigen::Vector2d(p.x() - q(0), p.y() - q(1));
    EXPECT_NEAR(phi, std::atan2(r_B.y(), r_B.x()), 1e-14);
    EXPECT_NEAR(row.dot(eta), (heading(advance(mm, q, eta, h)) - heading(advance(mm, q, eta, -h))) / (2 * h), 1e-6);
    obstacle_clearance(mm, o.obstacle(0), o.base_radius, q, row);
    EXPECT_NEAR(row.dot(eta), (clearance(advance(mm, q, eta, h)) - clearance(advance(mm, q, eta, -h))) / (2 * h), 1e-6);
    EXPECT_NEAR(clearance(q), std::hypot(q(0) - 1.5, q(1) - 0.8) - 0.3 - 0.68, 1e-15);
  }
}

class EveryResolver : public ::testing::TestWithParam<ResolverKind> {};

// The desired pose where the end-effector is and a moderate desired twist:
// nu is the twist, and every resolver must realise it.
TEST_P(EveryResolver, RealisesTheTaskVelocity) {
  const MobileManipulator mm = lwa3_rmp400();
  WholeBodyResolverOptions o = resolver_options();
  o.null_space_gain = 0.01;  // small secondary steps: mostly within the LWA3's slow joint-rate limits
  o.priority.heading_gain = 0.1;
  o.objective.obstacle_circles.resize(0);  // no obstacle constraint against the task (the qp)
  WholeBodyResolver r(mm, GetParam(), o);
  int unscaled = 0;
  std::mt19937 rng(4);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = random_configuration(mm, rng);
    const Pose here = whole_body_forward_kinematics(mm, q);
    const Vector6d twist = test::random_vector(6, rng, 0.02);
    WholeBodyInputs eta;
    const ResolverReport& rep = r.step(q, here, twist, eta);
    ASSERT_TRUE(rep.solved) << "trial " << trial;
    unscaled += rep.rate_scale == 1.0;
    WholeBodyJacobian Jn;
    whole_body_jacobian(mm, q, Jn);
    // Scaled into the rate limits, the direction is kept: J_n eta = s nu. The qp trades the
    // task against its slack (weight 1e4 against costs <= 1): ~1e-4 relative.
    const double tol = GetParam() == ResolverKind::kQp ? 2e-4 : 1e-10;
    EXPECT_LT((Jn * eta - rep.rate_scale * twist).norm(), tol * (1 + eta.norm())) << "trial " << trial;
    EXPECT_LT((r.task_command(q, here, twist) - twist).norm(), 1e-12);
  }
  EXPECT_GT(unscaled, 50);  // most steps realise the twist itself
}

// With no task motion, the step is the null-space motion: the end-effector
// stays, and the gradient modes climb H (dH/dt = g . eta >= 0).
TEST_P(EveryResolver, NullSpaceStepLeavesTheEndEffectorAndClimbsTheObjective) {
  const ResolverKind kind = GetParam();
  const MobileManipulator mm = lwa3_rmp400();
  WholeBodyResolverOptions o = resolver_options();
  o.objective.obstacle_circles.resize(0);  // no obstacle constraint against the task (the qp)
  WholeBodyResolver r(mm, kind, o);
  std::mt19937 rng(5);
  int moved = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = random_configuration(mm, rng);
    WholeBodyInputs eta;
    r.step(q, whole_body_forward_kinematics(mm, q), Vector6d::Zero(), eta);
    WholeBodyJacobian Jn;
    whole_body_jacobian(mm, q, Jn);
    EXPECT_LT((Jn * eta).norm(), (kind == ResolverKind::kQp ? 1e-3 : 1e-10) * (1 + eta.norm())) << "trial " << trial;
    moved += eta.norm() > 1e-6;
    if (kind == ResolverKind::kPriority || kind == ResolverKind::kQp) continue;  // tasks or costs, not gradient ascent
    SecondaryObjectiveOptions H = o.objective;
    if (kind == ResolverKind::kPinv) H.joint_limits = H.heading = H.obstacles = 0.0;
    WholeBodyInputs g;
    secondary_objective(mm, H, q, whole_body_forward_kinematics(mm, q).p, Jn, g);
    EXPECT_GE(g.dot(eta), -1e-12) << "trial " << trial;
  }
  EXPECT_GT(moved, 90);  // there was a secondary motion to check
}

TEST_P(EveryResolver, SingularOrUnreachableTasksGiveNoNaN) {
  const MobileManipulator mm = lwa3_rmp400();
  WholeBodyResolver r(mm, GetParam(), resolver_options());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(10);  // the arm stretched straight up: a wrist singularity
  Pose far = whole_body_forward_kinematics(mm, q);
  far.p.z() += 5.0;  // above the reach of the arm on the base
  std::mt19937 rng(6);
  const Vector6d twist6 = test::random_vector(6, rng, 3.0);
  WholeBodyInputs eta;
  const ResolverReport& rep = r.step(q, far, twist6, eta);
  EXPECT_TRUE(eta.allFinite());
  EXPECT_TRUE(rep.singular);
  EXPECT_LT(rep.min_singular_value, 0.02);
  EXPECT_LE(r.scale_into_limits(eta), 1.0 + 1e-12);  // within every rate limit
}

TEST_P(EveryResolver, StepDoesNotAllocate) {
  const MobileManipulator mm = lwa3_rmp400();
  WholeBodyResolver r(mm, GetParam(), resolver_options());
  std::mt19937 rng(7);
  const Eigen::VectorXd q = random_configuration(mm, rng);
  const Pose target = whole_body_forward_kinematics(mm, random_configuration(mm, rng));
  WholeBodyInputs eta;
  r.step(q, target, Vector6d::Zero(), eta);  // the qp's first step initialises ProxQP
  EXPECT_EQ(test::allocations_during([&] {
              for (int k = 0; k < 10; ++k) r.step(q, target, Vector6d::Constant(0.01 * k), eta);
            }),
            0u);
}

INSTANTIATE_TEST_SUITE_P(Kinds, EveryResolver, ::testing::ValuesIn(kAll),
                         [](const auto& info) { return std::string(options::enum_name(info.param)); });

TEST(WholeBodyResolver, UndampedModesScaleIntoTheRateLimits) {
  const MobileManipulator mm = lwa3_rmp400();
  WholeBodyResolver r(mm, ResolverKind::kPinv, resolver_options());
  std::mt19937 rng(8);
  const Eigen::VectorXd q = random_configuration(mm, rng);
  Vector6d twist = Vector6d::Zero();
  twist(0) = 20.0;  // 20 m/s forward: beyond every limit
  WholeBodyInputs eta;
  const ResolverReport& rep = r.step(q, whole_body_forward_kinematics(mm, q), twist, eta);
  EXPECT_LT(rep.rate_scale, 0.2);
  // The direction is kept: J_n eta is the commanded twist, scaled.
  WholeBodyJacobian Jn;
  whole_body_jacobian(mm, q, Jn);
  EXPECT_LT((Jn * eta - rep.rate_scale * twist).norm(), 1e-9);
  const Eigen::Vector2d wheels = wheel_speeds(mm.base(), eta(0), eta(1));
  EXPECT_LE(wheels.cwiseAbs().maxCoeff(), 30.4 * (1 + 1e-12));
  EXPECT_LE(std::abs(eta(0)), 1.5 * (1 + 1e-12));
  EXPECT_LE((eta.tail(7).array().abs() / mm.arm().velocity_limits().array()).maxCoeff(), 1 + 1e-12);
}

TEST(WholeBodyResolver, QpKeepsItsConstraintsWhereTheTaskCannot) {
  const MobileManipulator mm = lwa3_rmp400();
  const WholeBodyResolverOptions o = resolver_options();
  WholeBodyResolver r(mm, ResolverKind::kQp, o);
  std::mt19937 rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q = random_configuration(mm, rng);
    q(3 + trial % 7) = mm.arm().joint(trial % 7).limits.upper - 0.1;  // inside a damper's influence
    q.head<2>() << 1.5 + 1.0, 0.8;                                      // 0.02 m inside the obstacle's influence
    Vector6d twist = test::random_vector(6, rng, 3.0);
    WholeBodyInputs eta;
    const ResolverReport& rep = r.step(q, whole_body_forward_kinematics(mm, q), twist, eta);
    ASSERT_TRUE(rep.solved) << "trial " << trial;
    const double tol = 1e-7;
    const Eigen::Vector2d wheels = wheel_speeds(mm.base(), eta(0), eta(1));
    EXPECT_LE(wheels.cwiseAbs().maxCoeff(), 30.4 + tol);
    EXPECT_LE(std::abs(eta(0)), 1.5 + tol);
    EXPECT_LE(std::abs(eta(1)), 1.5 + tol);
    for (int i = 0; i < 7; ++i) EXPECT_LE(std::abs(eta(2 + i)), mm.arm().joint(i).limits.velocity + tol);
    // The damper: rho = 0.1 -> qd <= xi (0.1 - 0.05) / (0.3 - 0.05) = 0.2 rad/s.
    EXPECT_LE(eta(2 + trial % 7), 0.2 + tol) << "trial " << trial;
    // The obstacle damper: d' >= -xi_d (d - d_s) / (d_0 - d_s).
    WholeBodyRow row;
    const double d = obstacle_clearance(mm, o.objective.obstacle(0), o.objective.base_radius, q, row);
    ASSERT_LT(d, o.objective.obstacle_influence);
    EXPECT_GE(row.dot(eta), -0.5 * (d - 0.05) / (0.5 - 0.05) - tol);
  }
}

TEST(WholeBodyResolver, ReducedGradientKeepsAWellConditionedPartition) {
  const MobileManipulator mm = lwa3_rmp400();
  WholeBodyResolver r(mm, ResolverKind::kReducedGradient, resolver_options());
  std::mt19937 rng(10);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = random_configuration(mm, rng);
    WholeBodyInputs eta;
    r.step(q, whole_body_forward_kinematics(mm, q), Vector6d::Zero(), eta);
    WholeBodyJacobian Jn;
    whole_body_jacobian(mm, q, Jn);
    Matrix6d JA;
    for (int k = 0; k < 6; ++k) JA.col(k) = Jn.col(r.partition()(k));
    const Matrix6d JA_inverse = JA.inverse();  // Eigen's, independent of math/lu.hpp
    const auto norm1 = [](const Matrix6d& M) { return M.cwiseAbs().colwise().sum().maxCoeff(); };
    EXPECT_GE(1.0 / (norm1(JA) * norm1(JA_inverse)), 1e-3);
    // A permutation of 0..8.
    std::vector<int> cols(r.partition().data(), r.partition().data() + 9);
    std::sort(cols.begin(), cols.end());
    for (int i = 0; i < 9; ++i) EXPECT_EQ(cols[static_cast<size_t>(i)], i);
  }
}

TEST(WholeBodyResolver, WeightedLeastNormMovesTheBaseWhenAJointNearsItsLimit) {
  const MobileManipulator mm = lwa3_rmp400();
  WholeBodyResolverOptions o = resolver_options();
  o.null_space_gain = 0.0;
  WholeBodyResolver weighted(mm, ResolverKind::kWpinv, o), plain(mm, ResolverKind::kPinv, o);
  WholeBodyResolverOptions cheap_base = o;
  cheap_base.wpinv.base_weight = 1.0 / 25.0;
  WholeBodyResolver cheap(mm, ResolverKind::kWpinv, cheap_base);
  std::mt19937 rng(13);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q = random_configuration(mm, rng);
    const Pose here = whole_body_forward_kinematics(mm, q);
    const Vector6d twist = test::random_vector(6, rng, 0.01);
    WholeBodyInputs far, far_cheap, near, reference;
    // The base's cost decides how much of a small correction it takes.
    weighted.step(q, here, twist, far);
    cheap.step(q, here, twist, far_cheap);
    EXPECT_LT(far.head<2>().norm(), far_cheap.head<2>().norm()) << "trial " << trial;
    q(3 + 3) = mm.arm().joint(3).limits.upper - 0.02;  // joint 4 near its limit
    const Pose here_near = whole_body_forward_kinematics(mm, q);
    weighted.step(q, here_near, twist, near);
    plain.step(q, here_near, twist, reference);
    // The joint near its limit hardly moves; the base and the other joints take over.
    EXPECT_LT(std::abs(near(5)), 0.05 * std::abs(reference(5)) + 1e-12) << "trial " << trial;
    WholeBodyJacobian Jn;
    whole_body_jacobian(mm, q, Jn);
    EXPECT_LT((Jn * near - twist).norm(), 1e-10);
  }
}

TEST(WholeBodyResolver, PriorityTurnsTheBaseTowardsTheEndEffector) {
  const MobileManipulator mm = lwa3_rmp400();
  WholeBodyResolverOptions o = resolver_options();
  o.objective.obstacle_circles.resize(0);
  o.priority.heading_gain = 0.1;  // slow enough for the arm's joint-rate limits (no rate scaling)
  o.null_space_share = 1.0;       // nor a bound on the second level
  WholeBodyResolver r(mm, ResolverKind::kPriority, o);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = random_configuration(mm, rng);
    WholeBodyInputs eta;
    ASSERT_EQ(r.step(q, whole_body_forward_kinematics(mm, q), Vector6d::Zero(), eta).rate_scale, 1.0);
    WholeBodyJacobian Jn;
    whole_body_jacobian(mm, q, Jn);
    WholeBodyRow row;
    const double phi = heading_angle(mm, q, whole_body_forward_kinematics(mm, q).p, Jn, row);
    // The second level is met (the task leaves 3 degrees of freedom for one row), up to its damping.
    EXPECT_NEAR(row.dot(eta), -o.priority.heading_gain * phi, 1e-4 * (1 + std::abs(phi))) << "trial " << trial;
  }
}

TEST(PoseError, IsTheRotationVectorAndPositionDifference) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 100; ++trial) {
    const Pose a = test::random_pose(rng, 1.0);
    const Eigen::Vector3d w = test::random_vector(3, rng, 1.0).normalized() * (0.1 + 3.0 * trial / 100.0);
    Pose b = a;
    b.R = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * a.R;
    b.p += Eigen::Vector3d(0.1, -0.2, 0.3);
    const Vector6d e = pose_error(b, a);
    EXPECT_LT((e.head<3>() - Eigen::Vector3d(0.1, -0.2, 0.3)).norm(), 1e-14);
    EXPECT_LT((e.tail<3>() - w).norm(), 1e-9) << "angle " << w.norm();
  }
}

TEST(WholeBodyResolver, RefusesBadOptionsByName) {
  const MobileManipulator mm = lwa3_rmp400();
  WholeBodyResolverOptions o = resolver_options();
  o.position_gain = -1.0;
  EXPECT_EQ(refusal([&] { WholeBodyResolver(mm, ResolverKind::kDls, o); }),
            "options.position_gain: must be >= 0, got -1");
  o = resolver_options();
  o.qp.damper_stop = 0.4;
  EXPECT_NE(refusal([&] { WholeBodyResolver(mm, ResolverKind::kQp, o); }).find("options.qp.damper_stop"),
            std::string::npos);
  o = resolver_options();
  o.objective.obstacle_circles.resize(4);
  o.objective.obstacle_circles << 1, 2, 3, 4;
  EXPECT_NE(refusal([&] { WholeBodyResolver(mm, ResolverKind::kProjectedGradient, o); }).find("options.objective.obstacle_circles"),
            std::string::npos);
  o.objective.obstacle_circles.resize(3);
  o.objective.obstacle_circles << 1, 2, -0.5;
  EXPECT_NE(refusal([&] { WholeBodyResolver(mm, ResolverKind::kProjectedGradient, o); }).find("radius must be > 0"), std::string::npos);
  o = resolver_options();
  o.wpinv.base_weight = 0.0;
  EXPECT_EQ(refusal([&] { WholeBodyResolver(mm, ResolverKind::kWpinv, o); }),
            "options.wpinv.base_weight: must be > 0, got 0");
}

}  // namespace
}  // namespace mobman
