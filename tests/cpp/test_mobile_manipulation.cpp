// The adaptive whole-body loop (control/whole_body/mobile_manipulation_controller.hpp): real-time
// safety of its step on the coupled plant (no allocation), its refusals, and the oracle's m(t).
// Its closed-loop outcomes (adaptive against nominal and oracle) are tests/python/test_mobile_manipulation.py.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "mobman/experiments/mobile_manipulation.hpp"
#include "whole_body_fixtures.hpp"

namespace mobman {
namespace {

MobileManipulationControllerOptions controller_options(BaseParameterSource source) {
  MobileManipulationControllerOptions o;
  o.resolver_kind = ResolverKind::kPinv;
  o.parameters = source;
  o.natural_frequency = Vector7d::Constant(20.0);
  o.damping = Vector7d::Ones();
  o.x_icr = 0.21;
  o.resolver = test::resolver_options();
  o.kinematic = {2.0, 50.0, 10.0};
  o.base.settling_time_v = 0.4;
  o.base.settling_time_w = 0.4;
  o.base.filter_pole = 1.0;
  o.base.current_bandwidth = 300.0;
  GradientEstimatorOptions& e = o.base.estimator;
  e.gamma = ParameterVector::Constant(2, 20.0);
  e.initial = ParameterVector::Constant(2, 100.0);
  e.initial(1) = 19.88;
  e.lower = ParameterVector::Constant(2, 5.0);
  e.upper = ParameterVector::Constant(2, 300.0);
  e.alpha = 1.0;
  e.sigma = 0.0;
  e.dead_zone = 0.0;
  return o;
}

WholeBodyTaskOptions helix() {
  WholeBodyTaskOptions t;
  t.helix.centre << 0.0, 0.9, 1.0;
  t.helix.velocity << 0.0, 0.2, 0.0;
  t.helix.amplitude << 0.3, 0.0, 0.3;
  t.helix.phase << 0.0, 0.0, M_PI / 2;
  t.helix.angular_frequency = 0.3;
  t.helix.orientation_rpy << -M_PI / 2, 0.0, 0.0;
  return t;
}

FlangePayload payload(double pick, double release) {
  FlangePayload p;
  p.mass = 5.0;
  p.com << 0.0, 0.0, 0.05;
  p.principal_inertia = Eigen::Vector3d::Constant(0.01);
  p.pick_time = pick;
  p.release_time = release;
  return p;
}

Eigen::Matrix<double, 10, 1> start() {
  Eigen::Matrix<double, 10, 1> q;
  q << 0.0, 0.0, M_PI / 2, 0.1343, -0.0692, -0.1169, 1.0968, -0.0342, 0.5428, -1.5495;
  return q;
}

sim::LoopSettings loop(double duration) {
  sim::LoopSettings s;
  s.dt = 1e-3;
  s.substeps = 2;
  s.steps = static_cast<sim::StepCount>(std::lround(duration / s.dt));
  return s;
}

TEST(MobileManipulationController, StepDoesNotAllocate) {
  const MobileManipulator mm = test::lwa3_rmp400();
  const FlangePayload load = payload(0.2, 0.4);
  const WholeBodyPlant plant(mm, load);
  const WholeBodyTask task(helix());
  for (BaseParameterSource source : {BaseParameterSource::kAdaptive, BaseParameterSource::kOracle}) {
    MobileManipulationController ctl(mm, controller_options(source), 1e-3, load);
    WholeBodyPlant::State x = WholeBodyPlant::state(start(), Eigen::Matrix<double, 10, 1>::Zero());
    double sink = 0;
    auto rec = [&](sim::StepCount, double, const WholeBodyPlant::State&, const WholeBodyMeasurement& y,
                   const WholeBodyTaskSample&, const WholeBodyPlant::Input& u) noexcept {
      sink += y.q(0) + u(0) + ctl.estimates()(0);
    };
    test::expect_loop_does_not_allocate(plant, ctl, task, x, loop(0.5), rec);  // through both payload events
    EXPECT_TRUE(std::isfinite(sink));
  }
}

TEST(MobileManipulationController, TheOracleHoldsTheWholeRobotsMass) {
  // m(t) of the oracle against the masses of the parts, summed by hand.
  const MobileManipulator mm = test::lwa3_rmp400();
  const FlangePayload load = payload(0.1, 0.2);
  const WholeBodyPlant plant(mm, load);
  MobileManipulationController ctl(mm, controller_options(BaseParameterSource::kOracle), 1e-3, load);
  const WholeBodyTask task(helix());
  const WholeBodyPlant::State x = WholeBodyPlant::state(start(), Eigen::Matrix<double, 10, 1>::Zero());
  const double bare = mm.base().mass + mm.arm().total_mass();
  for (double t : {0.05, 0.15, 0.25}) {
    ctl.step(plant.measure(x), task.sample(t), t);
    EXPECT_NEAR(ctl.estimates()(0), bare + (t > 0.1 && t < 0.2 ? load.mass : 0.0), 1e-9) << t;
  }
}

TEST(MobileManipulationController, BadConfigurationRefusedNamingTheKey) {
  const MobileManipulator mm = test::lwa3_rmp400();
  MobileManipulationControllerOptions o = controller_options(BaseParameterSource::kAdaptive);
  o.x_icr = NAN;
  EXPECT_NE(test::refusal([&] { MobileManipulationController(mm, o, 1e-3); }).find("controller.x_icr"),
            std::string::npos);
  o = controller_options(BaseParameterSource::kAdaptive);
  o.damping(3) = -1.0;
  EXPECT_NE(test::refusal([&] { MobileManipulationController(mm, o, 1e-3); }).find("controller.damping"),
            std::string::npos);
  EXPECT_NE(test::refusal([&] {
              MobileManipulationController(mm, controller_options(BaseParameterSource::kAdaptive), 1e-3,
                                           payload(2.0, 1.0));
            }).find("payload.release_time"),
            std::string::npos);
}

}  // namespace
}  // namespace mobman
