// The arm's computed-torque tracking experiment (seed §3.2.7-3.2.8): the
// analytic Jdot qd against differences of J, the controller against the
// explicit (3.61) corrected, the joint reference against FK and the Jacobian,
// the literal (3.59) reported infeasible, tracking with an exact model to
// 1e-6 m, bounded with 10 % mass mismatch, PD + gravity worse, no allocation
// in the loop, bad settings refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "alloc_counter.hpp"
#include "mobman/dynamics/coriolis_matrix.hpp"
#include "mobman/dynamics/gravity.hpp"
#include "mobman/dynamics/mass_matrix.hpp"
#include "mobman/dynamics/rnea.hpp"
#include "mobman/kinematics/jacobian.hpp"
#include "mobman/kinematics/jacobian_derivative.hpp"
#include "mobman/model/joint_limits.hpp"
#include "mobman/model/model_scaling.hpp"
#include "mobman/experiments/arm_tracking.hpp"
#include "test_support.hpp"

namespace mobman {
namespace {

// The scaled (3.59) of data/arm_tracking.toml: p = c + (r sin wt, v t, r cos wt),
// flange pointing down.
CartesianPath feasible_path() {
  CartesianPath p;
  p.centre = {0.42, -0.1, 0.15};
  const double r = 0.1, w = 0.25;
  p.velocity = {0.0, 0.008, 0.0};
  p.amplitude = {r, 0.0, r};
  p.phase = {0.0, 0.0, M_PI / 2};
  p.angular_frequency = w;
  p.orientation = rotation_from_roll_pitch_yaw({0.0, M_PI, 0.0});
  return p;
}

JointReferenceOptions grid(double duration, double dt = 1e-3) {
  JointReferenceOptions o;
  o.dt = dt;
  o.steps = static_cast<int>(std::lround(duration / dt));
  o.initial_guess << 0.0, 0.5, 0.0, 1.2, 0.0, 1.2, 0.0;
  return o;
}

// The loop on the reference's grid.
sim::LoopSettings loop_on(const JointReferenceOptions& o) {
  sim::LoopSettings s;
  s.t0 = o.t0;
  s.dt = o.dt;
  s.steps = o.steps;
  return s;
}

JointGains gains() { return JointGains::from_frequency(Vector7d::Constant(10.0), Vector7d::Constant(1.0)); }

const Vector7d kInitialError = Vector7d::Constant(0.01);  // q(t0) = q_d(t0) - kInitialError, qd(t0) = qd_d(t0)

const ArmModel& plant_model() {  // the LWA3 with the scenario's friction smoothing (numerically stable at 1 kHz)
  static const ArmModel m = with_friction_smoothing(test::lwa3(), 0.05);
  return m;
}

const ArmModel& rigid_model() {  // the same without joint friction
  static const ArmModel m = scaled_model(plant_model(), {1.0, 1.0, 0.0});
  return m;
}

double max_ee_error(const sim::Log& log, double t_from) {
  const auto& t = log.channel("t").data;
  const auto& p = log.channel("ee_position").data;
  const auto& d = log.channel("ee_desired").data;
  double e = 0;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t_from)
      e = std::max(e, std::sqrt(std::pow(p[3 * k] - d[3 * k], 2) + std::pow(p[3 * k + 1] - d[3 * k + 1], 2) +
                                std::pow(p[3 * k + 2] - d[3 * k + 2], 2)));
  return e;
}

TEST(JacobianDerivative, MatchesCentralDifferenceOfJ) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = test::random_q(test::lwa3(), rng);
    const Eigen::VectorXd qd = test::random_q(test::lwa3(), rng);
    const double h = 1e-6;
    Jacobian Jp, Jm;
    jacobian(test::lwa3(), q + h * qd, Jp);
    jacobian(test::lwa3(), q - h * qd, Jm);
    const Eigen::Matrix<double, 6, 1> fd = (Jp - Jm) / (2 * h) * qd;
    EXPECT_LT((jacobian_derivative_times_velocity(test::lwa3(), q, qd) - fd).norm(), 1e-6 * (1 + fd.norm()));
  }
}

TEST(ComputedTorque, EqualsCorrected361) {
  std::mt19937 rng(7);
  const JointGains g = JointGains::from_frequency(Vector7d::Constant(8.0), Vector7d::Constant(0.7));
  EXPECT_NEAR(g.kp(0), 64.0, 1e-12);
  EXPECT_NEAR(g.kd(0), 2 * 0.7 * 8.0, 1e-12);
  ComputedTorque ctl(test::lwa3(), g);
  for (int trial = 0; trial < 10; ++trial) {
    ArmMeasurement y{test::random_q(test::lwa3(), rng), test::random_q(test::lwa3(), rng)};
    ArmReferenceSample r;
    r.q = test::random_q(test::lwa3(), rng);
    r.qd = test::random_q(test::lwa3(), rng);
    r.qdd = test::random_q(test::lwa3(), rng);
    MatrixJ M, C;
    VectorJ gq, F;
    mass_matrix(test::lwa3(), y.q, M);
    coriolis_matrix(test::lwa3(), y.q, y.qd, C);
    gravity(test::lwa3(), y.q, gq);
    friction(test::lwa3(), y.qd, F, FrictionModel::kSmooth);
    const Vector7d u = r.qdd + g.kd.cwiseProduct(r.qd - y.qd) + g.kp.cwiseProduct(r.q - y.q);
    const Vector7d expected = M * u + C * y.qd + gq + F;  // C qd, not C u
    EXPECT_LT((ctl.step(y, r, 0.0) - expected).norm(), 1e-9 * (1 + expected.norm()));
  }
}

// The plant inverts the dynamics: with u = rnea(q, qd, qdd) + F(qd) - T_d(t)
// it accelerates by qdd; demands beyond the peak torques are clamped.
TEST(ArmPlant, InvertsTheDynamicsWithFrictionDisturbanceAndSaturation) {
  std::mt19937 rng(11);
  ArmDisturbance d;
  d.bias.setConstant(0.3);
  d.amplitude.setConstant(0.2);
  d.frequency = 0.5;
  const ArmPlant plant(plant_model(), d);
  for (int trial = 0; trial < 10; ++trial) {
    const Vector7d q = test::random_q(plant_model(), rng), qd = 0.3 * Vector7d(test::random_q(plant_model(), rng));
    const Vector7d qdd = Vector7d(test::random_q(plant_model(), rng));
    VectorJ tau, F;
    rnea(plant_model(), q, qd, qdd, tau);
    friction(plant_model(), qd, F, FrictionModel::kSmooth);
    const double t = 0.37 * trial;
    const Vector7d u = Vector7d(tau + F) - plant.disturbance(t);
    ASSERT_TRUE((u.cwiseAbs().array() < plant.peak_torques().array()).all());
    const ArmPlant::State dx = plant.derivative(ArmPlant::state(q, qd), u, t);
    EXPECT_LT((dx.head<7>() - qd).norm(), 1e-15);
    EXPECT_LT((dx.tail<7>() - qdd).norm(), 1e-8);
  }
  Vector7d big = 10 * plant.peak_torques();
  big(2) = -big(2);
  const Vector7d a = plant.applied(big);
  EXPECT_EQ(a(0), plant.peak_torques()(0));
  EXPECT_EQ(a(2), -plant.peak_torques()(2));
  EXPECT_NEAR(plant.disturbance(0.5)(0), 0.3 + 0.2 * std::sin(M_PI * 0.5), 1e-15);
}

TEST(JointReference, ConsistentWithPathJacobianAndArmAngle) {
  FeasibilityReport rep;
  const JointReferenceOptions o = grid(12.0);
  const JointReference ref(test::lwa3(), feasible_path(), o, rep);
  ASSERT_TRUE(rep.complete) << rep.summary();
  EXPECT_TRUE(rep.feasible) << rep.summary();
  const SrsIk ik(test::lwa3());
  const CartesianPath path = feasible_path();
  for (int k = 1; k + 1 < ref.steps(); k += 997) {
    const double t = k * o.dt;
    const auto s = ref.sample(t);
    const Pose T = forward_kinematics(test::lwa3(), s.q);
    EXPECT_LT((T.p - path.position(t)).norm(), 1e-9);
    EXPECT_LT((T.R - path.orientation).norm(), 1e-9);
    EXPECT_NEAR(ik.arm_angle(s.q), rep.psi, 1e-9);
    Jacobian J;
    jacobian(test::lwa3(), s.q, J);
    EXPECT_LT((J.topRows<3>() * s.qd - path.velocity_at(t)).norm(), 1e-9);
    EXPECT_LT((J.bottomRows<3>() * s.qd).norm(), 1e-9);
    // Time derivatives of the grid agree with the analytic rates to O(dt^2).
    const Vector7d dq = (ref.q()[k + 1] - ref.q()[k - 1]) / (2 * o.dt);
    const Vector7d ddq = (ref.qd()[k + 1] - ref.qd()[k - 1]) / (2 * o.dt);
    EXPECT_LT((dq - s.qd).norm(), 1e-6);
    EXPECT_LT((ddq - s.qdd).norm(), 1e-5);
  }
}

TEST(JointReference, Literal359IsOutOfReach) {
  const FeasibilityReport rep = check_feasibility(test::lwa3(), CartesianPath::seed_3_59(), grid(10.0));
  EXPECT_FALSE(rep.feasible);
  EXPECT_FALSE(rep.complete);
  ASSERT_FALSE(rep.violations.empty());
  EXPECT_EQ(rep.violations[0].kind, "reach");
  EXPECT_EQ(rep.violations[0].time, 0.0);
  // (1, 0, 3) is 2.1 m from the shoulder at (0, 0, 0.3) minus what the arm reaches: well over 1 m out.
  EXPECT_GT(rep.max_out_of_reach, 1.0);
  EXPECT_NE(rep.summary().find("out of the arm's reach"), std::string::npos);
  // The experiment on the literal path reports it and does not simulate.
  ArmTrackingOptions o;
  o.simulation.duration = 1.0;
  o.simulation.dt = 1e-3;
  o.initial_error = kInitialError;
  const CartesianPath seed = CartesianPath::seed_3_59();
  o.trajectory.path.centre = seed.centre;
  o.trajectory.path.velocity = seed.velocity;
  o.trajectory.path.amplitude = seed.amplitude;
  o.trajectory.path.phase = seed.phase;
  o.trajectory.path.angular_frequency = seed.angular_frequency;
  o.trajectory.path.orientation_rpy.setZero();  // seed_3_59()'s identity orientation
  o.trajectory.initial_guess = grid(1.0).initial_guess;
  o.trajectory.ik_weights.setOnes();
  o.controller.kind = ArmControllerKind::kComputedTorque;
  o.controller.natural_frequency.setConstant(10.0);
  o.controller.damping.setConstant(1.0);
  o.plant.friction_smoothing_velocity = 0.05;  // the true arm is plant_model()
  o.plant.friction_scale = 1.0;
  const ArmTrackingResult res = run_arm_tracking(test::lwa3(), o);
  EXPECT_FALSE(res.report.complete);
  EXPECT_FALSE(res.report.feasible);
  EXPECT_FALSE(res.run.has_value()) << "an infeasible path must not be simulated";
}

// The true arm integrated through the articulated-body algorithm, not the
// controller's RNEA (ArmPlant's forward_dynamics is CRBA + RNEA bias up to 7
// joints): a wrong RNEA moves the plant and the controller apart instead of
// cancelling out in the closed loop.
struct AbaArmPlant : ArmPlant {
  using ArmPlant::ArmPlant;
  State derivative(const State& x, const Input& u, double t) const noexcept {
    const Eigen::Ref<const Eigen::VectorXd> q = x.head<7>(), qd = x.tail<7>();
    VectorJ F, qdd;
    friction(model(), qd, F, FrictionModel::kSmooth);
    const Vector7d tau = applied(u) - Vector7d(F) + disturbance(t);
    forward_dynamics_aba(model(), q, qd, tau, qdd);
    State dx;
    dx << x.tail<7>(), qdd;
    return dx;
  }
};

struct Runs {
  double rigid, friction_1khz, friction_10khz, no_hold_compensation, mismatch, pd;
};

// The tracking experiment on the plant's own models: the ABA plant on `plant`
// (no disturbance, no noise), the controller on `belief` with friction
// compensation, the joint reference on the loop's grid.
double run_error(const ArmModel& plant, const ArmModel& belief, ArmControllerKind kind, double dt = 1e-3,
                 bool hold = true) {
  const JointReferenceOptions o = grid(6.0, dt);
  FeasibilityReport rep;
  const JointReference ref(plant, feasible_path(), o, rep);
  EXPECT_TRUE(rep.complete) << rep.summary();
  EXPECT_GE(ref.steps(), o.steps);
  const sim::LoopSettings loop = loop_on(o);
  const AbaArmPlant arm(plant);
  const ArmReferenceSample r0 = ref.sample(loop.t0);
  const ArmPlant::State x0 = ArmPlant::state(r0.q - kInitialError, r0.qd);
  if (kind == ArmControllerKind::kComputedTorque) {
    ComputedTorque ctl(belief, gains(), true, hold ? loop.dt : 0.0);
    return max_ee_error(sim::run(arm, ctl, ref, x0, loop).log, 2.0);
  }
  PdGravity ctl(belief, gains(), r0.q, true);
  return max_ee_error(sim::run(arm, ctl, ref, x0, loop).log, 2.0);
}

const Runs& runs() {
  using K = ArmControllerKind;
  static const Runs r{run_error(rigid_model(), rigid_model(), K::kComputedTorque),
                      run_error(plant_model(), plant_model(), K::kComputedTorque),
                      run_error(plant_model(), plant_model(), K::kComputedTorque, 1e-4),
                      run_error(rigid_model(), rigid_model(), K::kComputedTorque, 1e-3, false),
                      run_error(plant_model(), scaled_model(plant_model(), {0.9, 1.0, 1.0}), K::kComputedTorque),
                      run_error(plant_model(), plant_model(), K::kPdGravity)};
  return r;
}

// Exact model, no noise: below 1e-6 m after the transient. At 1 kHz that holds
// for the rigid arm; the joints' Coulomb friction (slope b_s / delta over the
// wrist's small inertia, ~1e3 1/s) cannot be cancelled exactly by a torque
// held for 1 ms, so with friction it holds at 10 kHz and is ~1e-5 m at 1 kHz.
TEST(ArmTracking, ExactModelTracksBelowOneMicrometre) {
  EXPECT_LT(runs().rigid, 1e-6);
  EXPECT_LT(runs().friction_10khz, 1e-6);
  EXPECT_LT(runs().friction_1khz, 5e-5);
}

// The half-interval prediction removes the O(dt) lag of the held torque.
TEST(ArmTracking, HoldCompensationRemovesTheZeroOrderHoldLag) {
  EXPECT_GT(runs().no_hold_compensation, 20 * runs().rigid);
}

TEST(ArmTracking, MassMismatchBoundedAndWorse) {
  EXPECT_GT(runs().mismatch, 10 * runs().friction_1khz);
  EXPECT_LT(runs().mismatch, 0.05);
}

TEST(ArmTracking, PdGravityWorse) { EXPECT_GT(runs().pd, 10 * runs().friction_1khz); }

TEST(ArmTracking, LoopDoesNotAllocate) {
  const JointReferenceOptions o = grid(0.5);
  FeasibilityReport rep;
  const JointReference ref(plant_model(), feasible_path(), o, rep);
  ArmNoise noise;
  noise.position_std.setConstant(1e-5);
  const ArmPlant plant(plant_model(), {}, noise);
  const sim::LoopSettings loop = loop_on(o);
  ComputedTorque ct(plant_model(), gains());
  PdGravity pd(plant_model(), gains(), ref.sample(0).q);
  sim::Log log_ct(o.steps), log_pd(o.steps);
  sim::Recorder<ArmPlant, ComputedTorque, JointReference> rec_ct(log_ct, plant, ct, ref);
  sim::Recorder<ArmPlant, PdGravity, JointReference> rec_pd(log_pd, plant, pd, ref);
  ArmPlant::State x = ArmPlant::state(ref.sample(0).q, ref.sample(0).qd);
  const std::size_t before = test::allocation_count();
  const sim::LoopResult r1 = sim::run_loop(plant, ct, ref, x, loop, rec_ct);
  const sim::LoopResult r2 = sim::run_loop(plant, pd, ref, x, loop, rec_pd);
  EXPECT_EQ(test::allocation_count(), before);
  EXPECT_EQ(r1.steps_done, o.steps);
  EXPECT_EQ(r2.steps_done, o.steps);
}

TEST(ArmTracking, BadSettingsRefusedNamingTheField) {
  try {
    JointGains::from_frequency(Vector7d::Constant(-1.0), Vector7d::Constant(1.0));
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.natural_frequency"), std::string::npos);
  }
  EXPECT_THROW(scaled_model(test::lwa3(), {0.0, 1.0, 1.0}), ModelError);
  EXPECT_THROW(with_friction_smoothing(test::lwa3(), -1.0), ModelError);
  CartesianPath bad = feasible_path();
  bad.orientation(0, 0) = 2.0;
  EXPECT_THROW(check_feasibility(test::lwa3(), bad, grid(1.0)), ModelError);
}

// A configuration outside the joint limits is refused with the joint, its value and its limits;
// the limits themselves (6.25 rad on the LWA3's joint 1, data/lwa3.toml) pass.
TEST(JointLimits, ConfigurationOutsideTheLimitsIsRefusedNamingTheJoint) {
  const ArmModel& arm = test::lwa3();
  Vector7d q = Vector7d::Zero();
  EXPECT_NO_THROW(require_within_limits(arm, q, "q"));
  q(0) = arm.joint(0).limits.upper;
  EXPECT_NO_THROW(require_within_limits(arm, q, "q"));
  q(0) = std::nextafter(arm.joint(0).limits.upper, 10.0);
  try {
    require_within_limits(arm, q, "initial_error");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("initial_error: joint 1 (" + arm.joint(0).name + ") at ", 0), 0u)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("outside its limits [-6.25, 6.25]"), std::string::npos) << e.what();
  }
  q(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(require_within_limits(arm, q, "q"), ModelError);
  EXPECT_THROW(require_within_limits(arm, Eigen::VectorXd::Zero(6), "q"), ModelError);
}

// The sampled reference (the identification's exciting trajectories) against the path's own: the same
// samples give the same flange positions (FK of the IK solution: the path), the same limit ratios, and
// the experiment on it tracks as closely as the loop above on the path's reference.
TEST(JointReference, SampledEqualsThePathsReference) {
  const JointReferenceOptions o = grid(2.0);
  const JointReference path_ref(rigid_model(), feasible_path(), o);
  ASSERT_TRUE(path_ref.report().complete) << path_ref.report().summary();
  const JointReference sampled(rigid_model(), o.t0, o.dt, path_ref.q(), path_ref.qd(), path_ref.qdd());
  EXPECT_EQ(sampled.steps(), path_ref.steps());
  for (double t : {0.0, 0.7311, 1.999}) {
    EXPECT_TRUE(sampled.sample(t).q == path_ref.sample(t).q);
    EXPECT_LT((sampled.sample(t).position - path_ref.sample(t).position).norm(), 1e-9);
  }
  EXPECT_LT((sampled.report().max_velocity_ratio - path_ref.report().max_velocity_ratio).norm(), 1e-12);
  EXPECT_LT((sampled.report().max_torque_ratio - path_ref.report().max_torque_ratio).norm(), 1e-12);
  EXPECT_EQ(sampled.report().feasible, path_ref.report().feasible);
}

TEST(JointReference, SampledRefusesBadSamplesNamingThem) {
  const std::vector<Vector7d> one(3, Vector7d::Zero());
  std::vector<Vector7d> bad = one;
  bad[2](4) = std::nan("");
  const ArmModel arm = rigid_model();
  auto refused = [&](auto&& make, const std::string& text) {
    try {
      make();
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  refused([&] { JointReference(arm, 0.0, 1e-3, one, bad, one); }, "qd_d: sample 2 is not finite");
  refused([&] { JointReference(arm, 0.0, 1e-3, one, std::vector<Vector7d>(2), one); }, "qd_d: 2 samples, q_d has 3");
  refused([&] { JointReference(arm, 0.0, 0.0, one, one, one); }, "dt: must be finite and > 0");
  refused([&] { JointReference(arm, 0.0, 1e-3, {}, {}, {}); }, "q_d: needs at least one sample");
  Vector7d over = Vector7d::Zero();
  over(1) = 2 * arm.joint(1).limits.velocity;
  const JointReference fast(arm, 0.0, 1e-3, one, std::vector<Vector7d>(3, over), one);
  EXPECT_FALSE(fast.report().feasible);
  EXPECT_DOUBLE_EQ(fast.report().max_velocity_ratio(1), 2.0);
}

TEST(ArmJointTracking, TracksTheSampledReferenceAsTheExperimentDoes) {
  const JointReferenceOptions o = grid(6.0);
  const JointReference path_ref(rigid_model(), feasible_path(), o);
  const JointReference ref(rigid_model(), o.t0, o.dt, path_ref.q(), path_ref.qd(), path_ref.qdd());
  ArmControllerOptions c;
  c.natural_frequency.setConstant(10.0);
  c.damping.setConstant(1.0);
  sim::SimulationOptions s;
  s.duration = 6.0;
  s.dt = o.dt;
  const sim::RunResult exact = run_arm_joint_tracking(rigid_model(), rigid_model(), ref, c, s);
  EXPECT_LT(max_ee_error(exact.log, 0.0), 1e-6);  // starts on the reference: no transient
  const sim::RunResult light =
      run_arm_joint_tracking(rigid_model(), scaled_model(rigid_model(), {0.9, 1.0, 1.0}), ref, c, s);
  EXPECT_GT(max_ee_error(light.log, 0.0), 100 * max_ee_error(exact.log, 0.0));
  s.dt = 2e-3;
  EXPECT_THROW(run_arm_joint_tracking(rigid_model(), rigid_model(), ref, c, s), ModelError);  // not its grid
  s.dt = o.dt;
  s.duration = 7.0;
  EXPECT_THROW(run_arm_joint_tracking(rigid_model(), rigid_model(), ref, c, s), ModelError);  // beyond its end
}

}  // namespace
}  // namespace mobman
