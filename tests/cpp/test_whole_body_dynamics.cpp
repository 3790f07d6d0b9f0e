// The coupled dynamics of the mobile manipulator (dynamics/whole_body_*.hpp):
// invariants between independent algorithms (the CRBA's mass matrix against
// the RNEA's columns, the power identity nu^T (h - g) = 1/2 nu^T Mdot nu, the
// forward dynamics inverting the inverse), the wheel loads' balances, and
// allocation-free kernels. Pinocchio is the oracle in
// tests/python/test_whole_body_dynamics.py.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "alloc_counter.hpp"
#include "mobman/dynamics/effective_base_parameters.hpp"
#include "mobman/dynamics/whole_body_forward_dynamics.hpp"
#include "mobman/dynamics/whole_body_mass_matrix.hpp"
#include "mobman/dynamics/whole_body_reduced_dynamics.hpp"
#include "mobman/dynamics/whole_body_rnea.hpp"
#include "mobman/base/wheel_friction.hpp"
#include "mobman/io/number_table.hpp"
#include "mobman/plants/whole_body_plant.hpp"
#include "test_support.hpp"

namespace mobman {
namespace {

std::string data_file(const std::string& name) {
  std::string p = MOBMAN_LWA3_URDF;
  return p.substr(0, p.find_last_of('/') + 1) + name;
}

MobileManipulator robot(const Pose& mount, double x_icr = 0.0) {
  BaseParams p = load_base_params(data_file("rmp400.toml"));
  p.x_icr = x_icr;
  return MobileManipulator(test::lwa3(), p, BaseBody{0.265, 7.54, 12.61}, mount, WholeBodyLimits{1.5, 1.5, 30.0});
}

struct State {
  Eigen::VectorXd q, nu, nud;
};

State random_state(const MobileManipulator& mm, std::mt19937& rng) {
  State s;
  s.q.resize(mm.configuration_size());
  s.q << test::random_vector(3, rng, 2.0), test::random_q(mm.arm(), rng);
  s.nu = test::random_vector(mm.configuration_size(), rng, 1.0);
  s.nud = test::random_vector(mm.configuration_size(), rng, 2.0);
  return s;
}

class WholeBodyDynamicsTest : public ::testing::TestWithParam<int> {};

TEST_P(WholeBodyDynamicsTest, MassMatrixIsTheRneaColumnsAndPositiveDefinite) {
  std::mt19937 rng(static_cast<unsigned>(GetParam()));
  const MobileManipulator mm = robot(test::random_pose(rng));
  const int n = mm.configuration_size();
  for (int trial = 0; trial < 50; ++trial) {
    const State s = random_state(mm, rng);
    WholeBodyMassMatrix M;
    whole_body_mass_matrix(mm, s.q, M);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    WholeBodyVelocity g, col;
    whole_body_rnea(mm, s.q, zero, zero, g);
    for (int j = 0; j < n; ++j) {
      whole_body_rnea(mm, s.q, zero, Eigen::VectorXd::Unit(n, j), col);
      EXPECT_LT((M.col(j) - (col - g)).cwiseAbs().maxCoeff(), 1e-10) << "column " << j;
    }
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues()(0), 0.0);
    // M alone carries only the planar rows into B (ArmBaseRows::kPlanar); with the momentum matrix, all of them.
    WholeBodyMassMatrix M_full;
    MomentumMatrix A;
    whole_body_mass_matrix(mm, s.q, M_full, A);
    EXPECT_LT((M - M_full).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST_P(WholeBodyDynamicsTest, CoriolisTermsDoNoWork) {
  // nu^T C nu = 1/2 nu^T Mdot nu (Mdot - 2C skew), with C nu = h - g and
  // Mdot by central differences along qd_a = nu_a (M depends on q_a only).
  std::mt19937 rng(static_cast<unsigned>(GetParam()) + 100);
  const MobileManipulator mm = robot(test::random_pose(rng));
  const int n = mm.configuration_size();
  for (int trial = 0; trial < 50; ++trial) {
    const State s = random_state(mm, rng);
    WholeBodyVelocity h, g;
    whole_body_nonlinear_effects(mm, s.q, s.nu, h);
    whole_body_nonlinear_effects(mm, s.q, Eigen::VectorXd::Zero(n), g);
    const double eps = 1e-6;
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(n);
    dq.tail(n - 3) = s.nu.tail(n - 3) * eps;
    WholeBodyMassMatrix Mp, Mm;
    whole_body_mass_matrix(mm, s.q + dq, Mp);
    whole_body_mass_matrix(mm, s.q - dq, Mm);
    const double power = s.nu.dot(h - g), half_mdot = 0.5 * s.nu.dot((Mp - Mm) / (2 * eps) * s.nu);
    EXPECT_NEAR(power, half_mdot, 1e-6 * (1.0 + std::abs(power)));
  }
}

TEST_P(WholeBodyDynamicsTest, ForwardDynamicsInvertsTheInverse) {
  std::mt19937 rng(static_cast<unsigned>(GetParam()) + 200);
  const MobileManipulator mm = robot(test::random_pose(rng), 0.1);
  for (int trial = 0; trial < 50; ++trial) {
    const State s = random_state(mm, rng);
    WholeBodyVelocity tau, nud;
    whole_body_rnea(mm, s.q, s.nu, s.nud, tau);
    ASSERT_TRUE(whole_body_forward_dynamics(mm, s.q, s.nu, tau, nud));
    EXPECT_LT((nud - s.nud).cwiseAbs().maxCoeff(), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, WholeBodyDynamicsTest, ::testing::Values(1, 2, 3));

TEST(WholeBodyDynamics, BaseRowsDoNotDependOnThePlanarPose) {
  std::mt19937 rng(9);
  const MobileManipulator mm = robot(test::random_pose(rng));
  State s = random_state(mm, rng);
  WholeBodyVelocity a, b;
  whole_body_rnea(mm, s.q, s.nu, s.nud, a);
  s.q.head(3) << 4.0, -7.0, 2.5;
  whole_body_rnea(mm, s.q, s.nu, s.nud, b);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(WheelLoads, BalanceTheSupportAndLiftAWheelInsteadOfPulling) {
  const BaseParams p = load_base_params(data_file("rmp400.toml"));
  const double x[4] = {-p.rear_axle, p.front_axle, p.front_axle, -p.rear_axle};
  const double y[4] = {p.half_track, p.half_track, -p.half_track, -p.half_track};
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int lifted_cases = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    spatial::Force s;
    s.f.z() = 1000.0 + 500.0 * u(rng);
    // A ZMP anywhere in the support rectangle (its corners included).
    const double zx = (u(rng) > 0 ? p.front_axle : p.rear_axle) * u(rng), zy = p.half_track * u(rng);
    s.n << zy * s.f.z(), -zx * s.f.z(), 0.0;
    const WheelLoads L = wheel_loads(p, s);
    double fz = 0, mx = 0, my = 0;
    for (int i = 0; i < 4; ++i) fz += L.normal(i), mx += y[i] * L.normal(i), my -= x[i] * L.normal(i);
    EXPECT_NEAR(fz, s.f.z(), 1e-9);
    EXPECT_NEAR(mx, s.n.x(), 1e-9);
    EXPECT_NEAR(my, s.n.y(), 1e-9);
    EXPECT_GE(L.normal.minCoeff(), 0.0);
    EXPECT_GE(L.margin, 0.0);
    lifted_cases += L.lifted != 0;
  }
  EXPECT_GT(lifted_cases, 100);  // the three-wheel case is exercised
}

TEST(WheelLoads, OutsideTheRectangleTheRobotTipsAboutTheNearestEdge) {
  const BaseParams p = load_base_params(data_file("rmp400.toml"));
  spatial::Force s;
  s.f.z() = 1000.0;
  s.n.x() = (p.half_track + 0.1) * s.f.z();  // ZMP 0.1 m beyond the left edge
  const WheelLoads L = wheel_loads(p, s);
  EXPECT_NEAR(L.margin, -0.1, 1e-12);
  EXPECT_TRUE(L.tipping());
  EXPECT_NEAR(L.normal(0) + L.normal(1), 1000.0, 1e-9);  // all on the left wheels
  EXPECT_EQ(L.lifted, 0b1100);
  s.f.z() = -1.0;
  const WheelLoads up = wheel_loads(p, s);
  EXPECT_EQ(up.lifted, 0xF);
  EXPECT_EQ(up.margin, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(up.normal.norm(), 0.0);
}

TEST(WholeBodyDynamics, KernelsDoNotAllocate) {
  std::mt19937 rng(6);
  const MobileManipulator mm = robot(test::random_pose(rng), 0.1);
  const State s = random_state(mm, rng);
  const Eigen::VectorXd eta = test::random_vector(mm.input_size(), rng, 1.0);
  WholeBodyMassMatrix M;
  WholeBodyVelocity tau, nud;
  WholeBodyWrenches w;
  WholeBodyReducedDynamics d;
  double sink = 0;
  const std::size_t n = test::allocations_during([&] {
    whole_body_mass_matrix(mm, s.q, M);
    whole_body_rnea(mm, s.q, s.nu, s.nud, tau, w);
    whole_body_nonlinear_effects(mm, s.q, s.nu, tau);
    sink += whole_body_forward_dynamics(mm, s.q, s.nu, tau, nud);
    sink += wheel_loads(mm.base(), w.support).margin;
    sink += effective_base_parameters(mm, s.q.tail(7), s.nu.tail(7)).yaw_inertia_rate;
    whole_body_reduced_dynamics(mm, s.q, eta, eta, d);
    sink += d.R(0);
  });
  EXPECT_EQ(n, 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(MobileManipulator, RefusesAPayloadThatIsNotARigidBody) {
  const MobileManipulator mm = robot(Pose{});
  Inertial bad;
  bad.mass = 2.0;
  bad.inertia = Eigen::Vector3d(0.01, 0.01, 0.05).asDiagonal();  // violates the triangle inequality
  EXPECT_NE(test::refusal([&] { with_flange_payload(mm, bad); }).find("payload.inertia"), std::string::npos);
  bad.inertia.setZero();
  bad.mass = -1.0;
  EXPECT_NE(test::refusal([&] { with_flange_payload(mm, bad); }).find("payload.mass"), std::string::npos);
}

}  // namespace
}  // namespace mobman

namespace mobman {
namespace {

WholeBodyPlant::State plant_state(std::mt19937& rng, const MobileManipulator& mm) {
  Eigen::Matrix<double, 10, 1> q, nu;
  q << test::random_vector(3, rng, 2.0), test::random_q(mm.arm(), rng);
  nu = test::random_vector(10, rng, 0.8);
  return WholeBodyPlant::state(q, nu, test::random_vector(2, rng, 5.0));
}

TEST(WholeBodyPlant, AccelerationSolvesTheModelWithTheLoadsItCauses) {
  // M nud + h = Q - [G(nu) N(nud); 0] with N from the support at the solved
  // nud (an independent RNEA pass), wheel by wheel.
  std::mt19937 rng(12);
  const MobileManipulator mm = robot(test::random_pose(rng), 0.05);
  const WholeBodyPlant plant(mm);
  const BaseParams& p = mm.base();
  int lifted = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const WholeBodyPlant::State x = plant_state(rng, mm);
    WholeBodyPlant::Input u;
    u << test::random_vector(2, rng, 40.0), test::random_vector(7, rng, 400.0);  // joint torques saturate
    const WholeBodyPlant::Forces f = plant.forces(x, u, 0.0);
    const WholeBodyPlant::Measurement y = plant.measure(x);
    WholeBodyVelocity tau;
    WholeBodyWrenches w;
    whole_body_rnea(mm, y.q, y.nu, f.nud, tau, w);
    const WheelLoads N = wheel_loads(p, w.support);
    if (N.tipping()) continue;
    EXPECT_LT((N.normal - f.loads.normal).cwiseAbs().maxCoeff(), 1e-8);
    lifted += N.lifted != 0;
    const GroundResistance r = ground_resistance(p, y.nu(0), y.nu(1), y.nu(2), N.normal);
    VectorJ F;
    friction(mm.arm(), y.nu.tail(7), F, FrictionModel::kSmooth);
    WholeBodyVelocity Q(10);
    Q << f.side_torque.sum() / p.wheel_radius - r.longitudinal, -r.lateral,
        p.half_track * (f.side_torque(1) - f.side_torque(0)) / p.wheel_radius - r.moment, f.joint_torque - F;
    EXPECT_LT((tau - Q).cwiseAbs().maxCoeff(), 1e-8 * (1.0 + Q.cwiseAbs().maxCoeff())) << "trial " << trial;
  }
  EXPECT_GT(lifted, 0);  // random arm accelerations do lift wheels: the three-wheel set is exercised
}

TEST(WholeBodyPlant, PassiveMotionOnlyLosesEnergy) {
  // Zero voltages and joint torques: the arm falls and swings, the base
  // rolls and skids; joint friction, the ground's Coulomb forces and the
  // armatures' resistance dissipate (k_e = k_t: the drive converts power
  // without loss or gain). RK4 at 1 kHz for 3 s.
  const MobileManipulator mm = robot(Pose{}, 0.0);
  const WholeBodyPlant plant(mm);
  Eigen::Matrix<double, 10, 1> q, nu;
  q << 0.0, 0.0, 0.3, 0.2, 0.9, -0.3, 1.0, 0.4, -0.5, 0.3;
  nu << 0.5, 0.05, 0.4, 0.3, -0.2, 0.5, -0.2, 0.6, 0.3, -0.5;
  WholeBodyPlant::State x = WholeBodyPlant::state(q, nu);
  const WholeBodyPlant::Input u = WholeBodyPlant::Input::Zero();
  const double dt = 1e-3, e0 = plant.energy(x, 0.0);
  double previous = e0;
  for (int k = 0; k < 3000; ++k) {
    const auto f = [&](const WholeBodyPlant::State& s) { return plant.derivative(s, u, 0.0); };
    const WholeBodyPlant::State k1 = f(x), k2 = f(x + dt / 2 * k1), k3 = f(x + dt / 2 * k2), k4 = f(x + dt * k3);
    x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    const double e = plant.energy(x, 0.0);
    ASSERT_LE(e, previous + 1e-9 * e0) << "step " << k;
    previous = e;
  }
  EXPECT_LT(previous, e0 - 1.0);  // it did dissipate [J]
}

TEST(WholeBodyPlant, CarriesThePayloadBetweenItsTimes) {
  const MobileManipulator mm = robot(Pose{});
  FlangePayload load;
  load.mass = 4.0;
  load.com = Eigen::Vector3d(0.0, 0.0, 0.05);
  load.principal_inertia = Eigen::Vector3d(0.01, 0.01, 0.01);
  load.pick_time = 1.0;
  load.release_time = 3.0;
  const WholeBodyPlant plant(mm, load);
  const double bare = effective_base_parameters(plant.model_at(0.5), Vector7d::Zero(), Vector7d::Zero()).mass;
  EXPECT_NEAR(effective_base_parameters(plant.model_at(1.0), Vector7d::Zero(), Vector7d::Zero()).mass, bare + 4.0,
              1e-12);
  EXPECT_NEAR(effective_base_parameters(plant.model_at(3.0), Vector7d::Zero(), Vector7d::Zero()).mass, bare, 1e-12);
  load.release_time = 0.5;
  EXPECT_NE(test::refusal([&] { WholeBodyPlant(mm, load); }).find("payload.release_time"), std::string::npos);
  load.release_time = 3.0;
  load.principal_inertia = Eigen::Vector3d(0.01, 0.01, 0.05);
  EXPECT_NE(test::refusal([&] { WholeBodyPlant(mm, load); }).find("payload.inertia"), std::string::npos);
}

TEST(WholeBodyPlant, DoesNotAllocate) {
  std::mt19937 rng(3);
  const MobileManipulator mm = robot(test::random_pose(rng), 0.05);
  const WholeBodyPlant plant(mm);
  const WholeBodyPlant::State x = plant_state(rng, mm);
  const WholeBodyPlant::Input u = WholeBodyPlant::Input::Constant(3.0);
  double sink = 0;
  const std::size_t n = test::allocations_during([&] {
    sink += plant.derivative(x, u, 0.0).sum() + plant.measure(x).nu.sum() + plant.energy(x, 0.0);
  });
  EXPECT_EQ(n, 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace mobman
