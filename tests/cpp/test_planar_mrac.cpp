// The seed's MRAC experiment through the simulation loop: the closed loop is
// W_m with the true parameters, estimates converge on the seed's sine and stay
// in their sets, and the loop does not allocate.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "mobman/sim/closed_loop.hpp"
#include "mobman/experiments/planar_mrac.hpp"
#include "mobman/plants/payload.hpp"

namespace mobman {
namespace {

GradientEstimatorOptions estimator(double initial, double lower, double upper) {
  GradientEstimatorOptions o;
  o.gamma = ParameterVector::Constant(1, 1e6);
  o.alpha = 1e3;
  o.sigma = 0.0;
  o.dead_zone = 0.0;
  o.initial = ParameterVector::Constant(1, initial);
  o.lower = ParameterVector::Constant(1, lower);
  o.upper = ParameterVector::Constant(1, upper);
  return o;
}

PlanarMracOptions seed_options() {
  PlanarMracOptions o;  // (4.1), lambda = 1, (s + 1)^2
  o.model.wn = 10.0;
  o.model.zeta = 0.707;
  o.lambda = 1.0;
  o.filter_pole = 1.0;
  o.mass = estimator(175.0, 100.0, 250.0);
  o.inertia = estimator(5.469, 3.125, 7.813);
  return o;
}

sim::LoopSettings loop(double duration) {
  sim::LoopSettings s;
  s.dt = 1e-3;
  s.steps = static_cast<int>(duration / s.dt);
  return s;
}

// The same run for the experiment functions: `duration` at dt = 1 ms from rest at the origin.
PlanarRunOptions run_options(double duration) {
  PlanarRunOptions r;
  r.simulation.duration = duration;
  r.simulation.dt = 1e-3;
  r.initial_pose.setZero();
  r.initial_velocity.setZero();
  return r;
}

// A step of `size` [m] in x_d lasting `duration` [s].
StepOptions step_of(double size, double duration) {
  StepOptions s;
  s.size = size;
  s.duration = duration;
  return s;
}

// The step response with the estimators frozen at the options' initial values.
sim::RunResult frozen_step(const PlanarPlantOptions& plant, const PlanarMracOptions& o, double size,
                           double duration) {
  return planar_step_response(plant, o, o.mass.initial(0), o.inertia.initial(0), step_of(size, duration), 1e-3);
}

// The plant with m = 150 kg, I = 4.25 kg m^2 throughout.
const PlanarPlantOptions kSeedPlant{150.0, 4.25, std::nullopt};

const sim::Log::Channel& channel(const sim::Log& log, const char* name) { return log.channel(name); }

// Largest |x(t) - W_m step(t)| of a logged unit step of x.
double worst_step_departure(const sim::Log& log, const ReferenceModel& model) {
  const auto& t = channel(log, "t").data;
  const auto& pose = channel(log, "pose").data;
  double worst = 0.0;
  for (size_t k = 0; k < t.size(); ++k) worst = std::max(worst, std::abs(pose[3 * k] - model.step_response(t[k])));
  return worst;
}

// The log of a run that must not diverge.
sim::Log ok_log(sim::RunResult res) {
  EXPECT_TRUE(res.ok()) << "the state became non-finite at step " << res.steps_done;
  return std::move(res.log);
}

TEST(PlanarMrac, WithTheTrueParametersTheClosedLoopIsTheReferenceModel) {
  PlanarMracOptions o = seed_options();
  o.mass.initial(0) = 150.0;
  o.inertia.initial(0) = 4.25;
  const sim::Log log = ok_log(frozen_step(kSeedPlant, o, 1.0, 5.0));
  EXPECT_LT(worst_step_departure(log, o.model.model()), 1e-6);
  // y and theta stay at rest.
  const auto& t = channel(log, "t").data;
  const auto& pose = channel(log, "pose").data;
  for (size_t k = 0; k < t.size(); ++k) EXPECT_EQ(pose[3 * k + 1], 0.0);
}

TEST(PlanarMrac, WrongFrozenEstimatesDepartFromTheModel) {
  // The same check fails when the estimates are off: the test above can fail.
  PlanarMracOptions o = seed_options();
  o.mass.initial(0) = 200.0;
  const sim::Log log = ok_log(frozen_step(kSeedPlant, o, 1.0, 5.0));
  EXPECT_GT(worst_step_departure(log, o.model.model()), 1e-3);
}

TEST(PlanarMrac, SeedModeConvergesOnTheSine) {
  for (MassEstimation me : {MassEstimation::kAverage, MassEstimation::kSeparate, MassEstimation::kJoint}) {
    PlanarMracOptions o = seed_options();
    o.mass_estimation = me;
    const BaseTrajectory ref = BaseTrajectory::sine({0.0, 0.0}, 0.1, 1.0, 1.0);
    const sim::Log log = ok_log(run_planar_mrac(kSeedPlant, o, ref, run_options(20.0)));
    const auto& est = channel(log, "estimates").data;
    const size_t last = 3 * (static_cast<size_t>(log.rows()) - 1);
    EXPECT_NEAR(est[last], 150.0, 1.5);   // within 1 % by t = 20 s
    EXPECT_NEAR(est[last + 2], 4.25, 0.0425);
    for (size_t k = 0; k < est.size(); k += 3) {
      ASSERT_GE(est[k], 100.0);
      ASSERT_LE(est[k], 250.0);
      ASSERT_GE(est[k + 2], 3.125);
      ASSERT_LE(est[k + 2], 7.813);
    }
  }
}

TEST(PlanarMrac, JointEstimateFollowsAPayloadTheAverageDoesNot) {
  Payload payload;
  payload.time = 30.0;
  payload.mass = 190.0;
  payload.yaw_inertia = 5.383;
  const PlanarPlantOptions plant{150.0, 4.25, payload};
  const BaseTrajectory ref = BaseTrajectory::sine({0.0, 0.0}, 0.1, 1.0, 1.0);
  const PlanarRunOptions s = run_options(50.0);
  const int steps = s.simulation.loop().steps;
  ASSERT_EQ(steps, loop(50.0).steps);
  PlanarMracOptions o = seed_options();
  o.mass_estimation = MassEstimation::kJoint;
  const sim::Log joint = ok_log(run_planar_mrac(plant, o, ref, s));
  o.mass_estimation = MassEstimation::kAverage;
  const sim::Log average = ok_log(run_planar_mrac(plant, o, ref, s));
  const size_t last = 3 * (static_cast<size_t>(steps) - 1);
  EXPECT_NEAR(channel(joint, "estimates").data[last], 190.0, 1.9);
  EXPECT_NEAR(channel(joint, "estimates").data[last + 2], 5.383, 0.054);
  // x is not excited after the start (x_d'' = 0): m1_hat stays at 150 and the mean half-way.
  EXPECT_NEAR(channel(average, "mass_estimates").data[2 * static_cast<size_t>(steps - 1)], 150.0, 1.0);
  EXPECT_NEAR(channel(average, "estimates").data[last], 170.0, 1.0);
}

TEST(PlanarMrac, PrefilterMakesTheTrackingErrorVanish) {
  const BaseTrajectory ref = BaseTrajectory::sine({0.0, 0.0}, 0.1, 1.0, 1.0);
  const PlanarRunOptions s = run_options(30.0);
  const int steps = s.simulation.loop().steps;
  ASSERT_EQ(steps, loop(30.0).steps);
  PlanarMracOptions o = seed_options();
  const sim::Log lag = ok_log(run_planar_mrac(kSeedPlant, o, ref, s));
  o.prefilter = true;
  const sim::Log exact = ok_log(run_planar_mrac(kSeedPlant, o, ref, s));
  const size_t last = 3 * (static_cast<size_t>(steps) - 1);
  const auto err = [&](const sim::Log& l) {
    return std::abs(channel(l, "pose").data[last] - channel(l, "reference_pose").data[last]);
  };
  EXPECT_NEAR(err(lag), 2 * 0.707 / 10.0 * 0.1, 1e-4);  // W_m's ramp lag 2 zeta / wn * v
  EXPECT_LT(err(exact), 1e-9);
}

TEST(PlanarMrac, RefusesBadSettings) {
  EXPECT_THROW(DecoupledPlanarPlant(PlanarPlantOptions{-1.0, 4.0, std::nullopt}), ModelError);
  PlanarMracOptions o = seed_options();
  o.mass.initial(0) = 300.0;  // outside [100, 250]
  EXPECT_THROW(PlanarMrac{o}, ModelError);
  o = seed_options();
  o.lambda = 0.0;
  EXPECT_THROW(PlanarMrac{o}, ModelError);
  // A zero step is refused.
  try {
    frozen_step(PlanarPlantOptions{1.0, 1.0, std::nullopt}, seed_options(), 0.0, 1.0);
    ADD_FAILURE() << "a zero step must be refused";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("step.size"), std::string::npos) << e.what();
  }
}

TEST(PlanarMrac, TheLoopDoesNotAllocate) {
  const DecoupledPlanarPlant plant(kSeedPlant);
  const BaseTrajectory ref = BaseTrajectory::sine({0.0, 0.0}, 0.1, 1.0, 1.0);
  const PlanarMrac mrac(seed_options());
  using Loop = sim::ClosedLoop<DecoupledPlanarPlant, PlanarMrac, BaseTrajectory>;
  const Loop cl(plant, mrac, ref);
  Loop::State x = Loop::state(DecoupledPlanarPlant::State::Zero(), mrac.initial_state());
  sim::ZeroInput<DecoupledPlanarPlant::Input> none;
  double sink = 0.0;
  auto rec = [&](int, double t, const Loop::State& xs, const auto&, const auto&, const auto&) noexcept {
    sink += xs(0) + cl.control(xs, t)(0);
  };
  test::expect_loop_does_not_allocate(cl, none, ref, x, loop(2.0), rec);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace mobman
