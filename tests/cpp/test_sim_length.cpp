// Simulation length and parameter domains (issue 15): step counts are 64-bit
// and capped with a message naming duration, dt and the cap; every result
// says the time reached and whether the run stopped early; parameters of the
// control, model, reference and plant blocks are refused outside their domain
// at construction, under their own name.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "mobman/base/skid_steer_kinematics.hpp"
#include "mobman/control/adaptive/gradient_estimator.hpp"
#include "mobman/control/adaptive/indirect_mrac.hpp"
#include "mobman/control/arm/computed_torque.hpp"
#include "mobman/control/base/kinematic_tracking.hpp"
#include "mobman/experiments/planar_mrac.hpp"
#include "mobman/io/number_table.hpp"
#include "mobman/plants/free_body_plant.hpp"
#include "mobman/references/joint_reference.hpp"
#include "mobman/sim/run.hpp"
#include "test_support.hpp"

namespace mobman {
namespace {

using test::refusal;

#define EXPECT_REFUSED(call, text) EXPECT_NE(refusal([&] { (void)(call); }).find(text), std::string::npos) \
    << "'" << refusal([&] { (void)(call); }) << "' lacks '" << (text) << "'"

constexpr sim::StepCount k2p31 = sim::StepCount{1} << 31, k2p32 = sim::StepCount{1} << 32;

TEST(StepCount, TheIssuesExampleIsCountedInSixtyFourBitsAndRefused) {
  // 4294967396 = 2^32 + 100 periods: a 32-bit count wrapped to 100.
  const std::string m = refusal([] { sim::step_count(4294967.396, 0.001, "simulation"); });
  EXPECT_NE(m.find("simulation.duration"), std::string::npos) << m;
  EXPECT_NE(m.find("4294967.396 s / 0.001 s = 4294967396 control periods"), std::string::npos) << m;
  EXPECT_NE(m.find("cap of " + std::to_string(sim::kMaxSteps)), std::string::npos) << m;
}

TEST(StepCount, AroundTwoToTheThirtyOneAndThirtyTwoNothingWraps) {
  for (const sim::StepCount n : {k2p31 - 1, k2p31, k2p31 + 1, k2p32 - 1, k2p32, k2p32 + 100, k2p32 + k2p31,
                                 k2p32 + k2p31 + 1, 2 * k2p32 + 5}) {
    const std::string m = refusal([&] { sim::step_count(static_cast<double>(n), 1.0, ""); });
    EXPECT_NE(m.find("= " + std::to_string(n) + " control periods"), std::string::npos) << n << ": " << m;
  }
  EXPECT_NE(refusal([] { sim::step_count(1e300, 1e-300, ""); }).find("inf control periods"), std::string::npos);
}

TEST(StepCount, TheCapIsInclusiveAndShortRunsAreCountedExactly) {
  EXPECT_EQ(sim::step_count(static_cast<double>(sim::kMaxSteps), 1.0, ""), sim::kMaxSteps);
  EXPECT_EQ(sim::step_count(sim::kMaxSteps * 1e-3, 1e-3, ""), sim::kMaxSteps);
  EXPECT_REFUSED(sim::step_count(static_cast<double>(sim::kMaxSteps + 1), 1.0, ""), "more than the cap");
  EXPECT_EQ(sim::step_count(20.0, 1e-3, ""), 20000);
  EXPECT_EQ(sim::step_count(1e-3, 1e-3, ""), 1);
  EXPECT_REFUSED(sim::step_count(0.5e-3, 1e-3, "step"), "step.duration: must be >= dt = 0.001 s, got 0.0005");
  EXPECT_REFUSED(sim::step_count(-2147483548.0, 1e-3, ""), "duration: must be >= dt");
  EXPECT_REFUSED(sim::step_count(1.0, 0.0, "x"), "x.dt: must be > 0");
  EXPECT_REFUSED(sim::step_count(std::nan(""), 1e-3, ""), "duration: must be >= dt");
}

TEST(StepCount, OptionsRefuseLongRunsAtValidation) {
  sim::SimulationOptions s;
  s.duration = 4294967.396;
  s.dt = 1e-3;
  EXPECT_REFUSED(validate(s, "simulation"), "simulation.duration: duration / dt");
  EXPECT_REFUSED(s.loop(), "4294967396 control periods");
  sim::LoopSettings loop;
  loop.dt = 1e-3;
  for (const sim::StepCount n : {k2p31, k2p32 + 100, sim::kMaxSteps + 1, sim::StepCount{0}, -k2p31})
    EXPECT_REFUSED((loop.steps = n, validate(loop, "loop")),
                   "loop.steps: must be an integer in [1, " + std::to_string(sim::kMaxSteps) + "], got " +
                       std::to_string(n));
  loop.steps = sim::kMaxSteps;
  EXPECT_NO_THROW(validate(loop, "loop"));
}

TEST(StepCount, TheJointReferenceGridIsCheckedBeforeAnythingIsAllocated) {
  ArmPathOptions p;
  p.initial_guess = Vector7d::Zero();
  p.ik_weights = Vector7d::Ones();
  JointReferenceOptions o = p.on_grid(0.0, 1e-3, k2p32 + 1);
  CartesianPath path;
  // steps: the grid's own key (Python's JointReference(..., steps)), not a [simulation] key.
  EXPECT_REFUSED(JointReference(test::lwa3(), path, o), "steps: must be an integer in [1, ");
  EXPECT_EQ(refusal([&] { JointReference(test::lwa3(), path, o); }).rfind("steps:", 0), 0u);
  o = p.on_grid(0.0, -1.0, 10);
  EXPECT_EQ(refusal([&] { JointReference(test::lwa3(), path, o); }).rfind("dt: must be > 0, got -1", 0), 0u);
  o = p.on_grid(std::nan(""), 1e-3, 10);
  EXPECT_EQ(refusal([&] { JointReference(test::lwa3(), path, o); }).rfind("t0: must be finite, got nan", 0), 0u);
}

// x' = x^2 from x(0) = 1: x = 1/(1 - t), infinite at t = 1.
struct BlowUp {
  using State = Eigen::Matrix<double, 1, 1>;
  using Input = Eigen::Matrix<double, 1, 1>;
  using Measurement = State;
  static constexpr int kPositions = 0;
  State derivative(const State& x, const Input&, double) const noexcept { return x.cwiseProduct(x); }
  Measurement measure(const State& x) const noexcept { return x; }
};
struct Nothing {
  using Sample = double;
  double sample(double) const noexcept { return 0.0; }
};
struct Idle {
  BlowUp::Input step(const BlowUp::Measurement&, double, double) noexcept { return BlowUp::Input::Zero(); }
};

TEST(RunResult, ARunThatStopsEarlySaysSoAndWhen) {
  sim::LoopSettings s;
  s.dt = 0.01;
  s.steps = 300;  // 3 s
  Idle idle;
  const sim::RunResult res = sim::run(BlowUp{}, idle, Nothing{}, BlowUp::State::Ones(), s);
  EXPECT_EQ(res.status, sim::LoopStatus::kNonFinite);
  EXPECT_FALSE(res.ok());
  EXPECT_STREQ(sim::status_name(res.status), "non_finite");
  EXPECT_GT(res.steps_done, 90);
  EXPECT_LT(res.steps_done, 300);
  EXPECT_DOUBLE_EQ(res.t_end, static_cast<double>(res.steps_done) * s.dt);
  EXPECT_LT(res.t_end, 1.5);
  s.steps = 50;  // 0.5 s: finite all along
  const sim::RunResult ok = sim::run(BlowUp{}, idle, Nothing{}, BlowUp::State::Ones(), s);
  EXPECT_TRUE(ok.ok());
  EXPECT_EQ(ok.steps_done, 50);
  EXPECT_DOUBLE_EQ(ok.t_end, 0.5);
}

ReferenceModel seed_model() { return ReferenceModel(10.0, 0.707); }

TEST(ParameterDomains, MatchingGainsNeedAStablePoleAndAPositiveMass) {
  const double bad[] = {-1.0, 0.0, std::nan(""), std::numeric_limits<double>::infinity()};
  for (const double v : bad) {
    EXPECT_REFUSED(MrcGains::matching(seed_model(), v, 175.0), "lambda: must be > 0, got ");
    EXPECT_REFUSED(MrcGains::matching(seed_model(), 1.0, v), "m: must be > 0, got ");
  }
  EXPECT_REFUSED(MrcGains::matching(seed_model(), 1.0, -175.0), "m: must be > 0, got -175");
  EXPECT_DOUBLE_EQ(MrcGains::matching(seed_model(), 1.0, 100.0).c0, 100.0 * 100.0);
}

TEST(ParameterDomains, TheIndirectControllersPolesAreNamedAsTheyAreConfigured) {
  EXPECT_REFUSED(IndirectMrac(seed_model(), 1.0, -1.0), "filter_pole: must be > 0, got -1");
  EXPECT_REFUSED(IndirectMrac(seed_model(), 0.0, 1.0), "lambda: must be > 0, got 0");
}

TEST(ParameterDomains, TheTurningModelNeedsAPositiveTrackAndRadius) {
  EXPECT_REFUSED(turning_radius(1.0, 0.5, -0.62), "track: must be > 0, got -0.62");
  EXPECT_REFUSED(turning_radius(1.0, 0.5, 0.0), "track: must be > 0, got 0");
  EXPECT_REFUSED(turning_radius(std::nan(""), 0.5, 0.62), "v_outer: must be finite");
  EXPECT_REFUSED(side_speeds_for_turn(-1.0, 0.8, 0.62), "radius: must be >= 0, got -1");
  EXPECT_REFUSED(side_speeds_for_turn(-std::numeric_limits<double>::infinity(), 0.8, 0.62), "radius: must be >= 0");
  EXPECT_REFUSED(side_speeds_for_turn(1.0, 0.8, -0.62), "track: must be > 0");
  EXPECT_EQ(side_speeds_for_turn(std::numeric_limits<double>::infinity(), 0.8, 0.62), Eigen::Vector2d(0.8, 0.8));
}

TEST(ParameterDomains, TheEstimatorsSetHasItsOwnSize) {
  GradientEstimatorOptions o;
  o.gamma = ParameterVector::Constant(2, 1.0);
  o.initial = ParameterVector::Constant(2, 1.0);
  o.lower = ParameterVector::Constant(2, 0.0);
  o.upper = ParameterVector::Constant(2, 2.0);
  o.alpha = o.sigma = o.dead_zone = 0.0;
  const GradientEstimator e(o);
  EXPECT_TRUE(e.contains(ParameterVector::Constant(2, 1.0)));
  EXPECT_FALSE(e.contains(ParameterVector::Constant(3, 1.0)));
  EXPECT_FALSE(e.contains(ParameterVector::Constant(1, 1.0)));
  EXPECT_REFUSED(e.require_size(ParameterVector::Constant(3, 1.0), "theta"), "theta: needs 2 entries");
}

BaseParams rmp400() {
  std::string p = MOBMAN_LWA3_URDF;
  return load_base_params(p.substr(0, p.find_last_of('/') + 1) + "rmp400.toml");
}

TEST(ParameterDomains, APayloadComesOnBoardDuringTheRun) {
  Payload payload{-5.0, 200.0, 6.0};
  EXPECT_REFUSED(FreeBodyPlant(rmp400(), payload), "payload.time: must be >= 0, got -5");
  PlanarPlantOptions planar;
  planar.mass = 175.0;
  planar.yaw_inertia = 5.0;
  planar.payload = payload;
  EXPECT_REFUSED(DecoupledPlanarPlant(planar), "plant.payload.time: must be >= 0, got -5");
  payload.time = 30.0;
  EXPECT_NO_THROW(FreeBodyPlant(rmp400(), payload));
  EXPECT_REFUSED(payload.require_within(20.0, "payload"), "payload.time: must be < 20 s, the end of the run");
}

TEST(ParameterDomains, FrozenEstimatesOfTheStepResponseAreMasses) {
  PlanarPlantOptions plant;
  plant.mass = 175.0;
  plant.yaw_inertia = 5.0;
  StepOptions step;
  step.size = 1.0;
  step.duration = 1.0;
  const PlanarMracOptions controller;  // not reached: the estimates are refused first
  EXPECT_REFUSED(planar_step_response(plant, controller, std::numeric_limits<double>::infinity(), 5.0, step, 1e-3),
                 "m_hat: must be > 0, got inf");
  EXPECT_REFUSED(planar_step_response(plant, controller, 175.0, -1.0, step, 1e-3), "I_hat: must be > 0, got -1");
}

}  // namespace
}  // namespace mobman
