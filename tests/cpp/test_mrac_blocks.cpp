// Building blocks of the adaptive controller: reference model, filters,
// gradient estimator with projection, model-reference gains and closed loop.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <complex>
#include <random>

#include "mobman/control/adaptive/indirect_mrac.hpp"
#include "mobman/sim/integrators.hpp"

namespace mobman {
namespace {

TEST(ReferenceModel, SeedModelMeetsItsSpecifications) {
  const ReferenceModel wm(10.0, 0.707);  // (4.1)
  EXPECT_LT(wm.settling_time(), 2.0);
  EXPECT_LT(wm.overshoot_pct(), 5.0);
  EXPECT_NEAR(wm.overshoot_pct(), 4.33, 0.01);
  EXPECT_NEAR(wm.A()(1, 1), -14.14, 1e-12);
}

TEST(ReferenceModel, FromSpecsIsExact) {
  for (double ts : {0.5, 2.0, 7.0})
    for (double po : {0.0, 1.0, 5.0, 20.0}) {
      const ReferenceModel wm = ReferenceModel::from_specs(ts, po);
      EXPECT_NEAR(wm.settling_time(), ts, 1e-9 * ts) << ts << " " << po;
      EXPECT_NEAR(wm.overshoot_pct(), po, 1e-9);
      // The settling time is where the response leaves the 2 % band for the last time.
      EXPECT_NEAR(std::abs(wm.step_response(wm.settling_time()) - 1.0), 0.02, 1e-9);
      for (double t = ts * 1.0001; t < 5 * ts; t += ts / 997) EXPECT_LT(std::abs(wm.step_response(t) - 1.0), 0.02);
    }
  EXPECT_THROW(ReferenceModel::from_specs(-1.0, 5.0), ModelError);
  EXPECT_THROW(ReferenceModel::from_specs(1.0, 100.0), ModelError);
  EXPECT_THROW(ReferenceModel(0.0, 0.7), ModelError);
  EXPECT_THROW(ReferenceModel(1.0, -0.1), ModelError);
}

TEST(ReferenceModel, StepResponseSolvesTheStateSpaceModel) {
  for (double zeta : {0.3, 0.707, 1.0, 2.5}) {
    const ReferenceModel wm(4.0, zeta);
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    const double h = 1e-3;
    double worst = 0.0;
    for (int k = 1; k <= 3000; ++k) {
      x = sim::rk4_step([&](const Eigen::Vector2d& s, double) { return Eigen::Vector2d(wm.A() * s + wm.b()); }, x, 0, h);
      worst = std::max(worst, std::abs(x(0) - wm.step_response(k * h)));
    }
    EXPECT_LT(worst, 1e-9) << zeta;
  }
}

TEST(ReferenceModel, InverseMakesTheModelFollowTheTrajectory) {
  const ReferenceModel wm(10.0, 0.707);
  // Start on the trajectory y_d = sin t: the model output stays on it.
  Eigen::Vector2d x(0.0, 1.0);
  const double h = 1e-3;
  for (int k = 0; k < 5000; ++k) {
    x = sim::rk4_step([&](const Eigen::Vector2d& s, double t) {
      return Eigen::Vector2d(wm.A() * s + wm.b() * wm.inverse(std::sin(t), std::cos(t), -std::sin(t)));
    }, x, k * h, h);
  }
  EXPECT_NEAR(x(0), std::sin(5.0), 1e-9);
}

TEST(LtiFilter, MatrixExponentialOfARotationGenerator) {
  Eigen::Matrix2d W;
  W << 0, -2.5, 2.5, 0;
  const Eigen::Matrix2d E = matrix_exponential<2>(W);
  EXPECT_NEAR(E(0, 0), std::cos(2.5), 1e-15);
  EXPECT_NEAR(E(1, 0), std::sin(2.5), 1e-15);
  Eigen::Matrix3d D = Eigen::Vector3d(-30.0, 0.1, 2.0).asDiagonal();
  const Eigen::Matrix3d ED = matrix_exponential<3>(D);
  EXPECT_NEAR(ED(0, 0) / std::exp(-30.0), 1.0, 1e-13);
  EXPECT_NEAR(ED(2, 2) / std::exp(2.0), 1.0, 1e-14);
}

std::complex<double> frequency_response(const LtiFilter<2>& f, double w) {
  const Eigen::Matrix2cd M = std::complex<double>(0, w) * Eigen::Matrix2cd::Identity() - f.A.cast<std::complex<double>>();
  return (f.c.cast<std::complex<double>>() * M.inverse() * f.b.cast<std::complex<double>>())(0) + f.d;
}

TEST(LtiFilter, TransferFunctionsAreTheSeeds) {
  const double l = 1.3;
  for (double w : {0.01, 0.7, 3.0, 100.0}) {
    const std::complex<double> s(0, w), den = (s + l) * (s + l);
    EXPECT_LT(std::abs(frequency_response(second_order_lag(l), w) - 1.0 / den), 1e-14);
    EXPECT_LT(std::abs(frequency_response(second_derivative_filter(l), w) - s * s / den), 1e-12);
  }
  EXPECT_THROW(first_order_lag(0.0), ModelError);
  EXPECT_THROW(second_order_lag(-1.0), ModelError);
}

TEST(LtiFilter, ZeroOrderHoldDiscretisationIsExactForHeldInputs) {
  const double l = 2.0, dt = 0.01;
  const auto d1 = discretize(first_order_lag(l), dt);
  const auto d2 = discretize(second_order_lag(l), dt);
  Eigen::Matrix<double, 1, 1> x1 = Eigen::Matrix<double, 1, 1>::Zero();
  Eigen::Vector2d x2 = Eigen::Vector2d::Zero();
  for (int k = 1; k <= 300; ++k) {
    x1 = d1.next(x1, 1.0);
    x2 = d2.next(x2, 1.0);
    const double t = k * dt;
    EXPECT_NEAR(x1(0), (1 - std::exp(-l * t)) / l, 1e-14);
    EXPECT_NEAR(x2(0), (1 - std::exp(-l * t) * (1 + l * t)) / (l * l), 1e-14);
  }
  EXPECT_THROW(discretize(first_order_lag(1.0), 0.0), ModelError);
}

TEST(MrcGains, MatchTheSeedNumbers) {
  const MrcGains g = MrcGains::matching(ReferenceModel(10.0, 0.707), 1.0, 150.0);
  EXPECT_NEAR(g.theta1, -14.14, 1e-12);
  EXPECT_NEAR(g.theta2, 14.14 * 150.0, 1e-9);   // docs/seed-errata.md: +14.14 m, not -14.14 m
  EXPECT_NEAR(g.theta3, -114.14 * 150.0, 1e-9);
  EXPECT_NEAR(g.c0, 100.0 * 150.0, 1e-9);
}

// Plant y = u/(m s^2) with the controller's filters, integrated together.
struct ClosedLoop {
  IndirectMrac mrac;
  double m_true, m_hat;
  using X = Eigen::Matrix<double, 8, 1>;  // y, dy, controller states
  X derivative(double r, const X& x) const {
    const IndirectMrac::State c = x.tail<6>();
    const double u = mrac.control(c, m_hat, x(0), r);
    X d;
    d << x(1), u / m_true, mrac.derivative(c, u, x(0));
    return d;
  }
};

TEST(IndirectMrac, WithTheTrueMassTheClosedLoopIsTheReferenceModel) {
  for (double lambda : {1.0, 3.0}) {
    const ReferenceModel wm(10.0, 0.707);
    ClosedLoop cl{IndirectMrac(wm, lambda, 1.0), 150.0, 150.0};
    ClosedLoop::X x = ClosedLoop::X::Zero();
    const double h = 1e-3;
    double worst = 0.0;
    for (int k = 1; k <= 5000; ++k) {
      x = sim::rk4_step([&](const ClosedLoop::X& s, double) { return cl.derivative(1.0, s); }, x, 0, h);
      worst = std::max(worst, std::abs(x(0) - wm.step_response(k * h)));
    }
    EXPECT_LT(worst, 1e-6) << lambda;
  }
}

TEST(IndirectMrac, ParametricModelHoldsForAnyInput) {
  // z = m phi holds exactly for the plant (after the filters' transients,
  // here zero since every state starts at rest).
  const IndirectMrac mrac(ReferenceModel(10.0, 0.707), 1.0, 1.0);
  const double m = 150.0, h = 1e-3;
  Eigen::Matrix<double, 8, 1> x = Eigen::Matrix<double, 8, 1>::Zero();
  auto f = [&](const Eigen::Matrix<double, 8, 1>& s, double t) {
    const double u = 100.0 * std::sin(2.0 * t) + 30.0 * std::cos(0.3 * t);
    Eigen::Matrix<double, 8, 1> d;
    d << s(1), u / m, mrac.derivative(s.tail<6>(), u, s(0));
    return d;
  };
  for (int k = 0; k < 10000; ++k) {
    x = sim::rk4_step(f, x, k * h, h);
    if (k % 1000 == 999) {
      const IndirectMrac::State c = x.tail<6>();
      EXPECT_NEAR(mrac.z(c), m * mrac.phi(c, x(0)), 1e-7 * std::max(1.0, std::abs(mrac.z(c))));
    }
  }
}

GradientEstimatorOptions box_options(int n) {
  GradientEstimatorOptions o;
  o.gamma = ParameterVector::Constant(n, 5.0);
  o.initial = ParameterVector::Constant(n, 1.0);
  o.lower = ParameterVector::Constant(n, 0.5);
  o.upper = ParameterVector::Constant(n, 4.0);
  o.alpha = 1.0;
  o.sigma = 0.0;
  o.dead_zone = 0.0;
  return o;
}

TEST(GradientEstimator, UnbiasedOnNoiseFreePersistentlyExcitingData) {
  GradientEstimator est(box_options(3));
  const ParameterVector truth = (ParameterVector(3) << 2.0, 0.7, 3.5).finished();
  const double dt = 1e-3;
  for (int k = 0; k < 200000; ++k) {
    const double t = k * dt;
    const ParameterVector phi = (ParameterVector(3) << std::sin(t), std::cos(2.1 * t), 1.0).finished();
    est.update(truth.dot(phi), phi, dt);
  }
  EXPECT_LT((est.estimate() - truth).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(GradientEstimator, ProjectionNeverLeavesTheSet) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 50.0);
  for (bool ball : {false, true}) {
    GradientEstimatorOptions o = box_options(2);
    o.gamma = ParameterVector::Constant(2, 1e3);
    if (ball) {
      o.ball_center = ParameterVector::Constant(2, 1.5);
      o.ball_radius = 0.8;
    }
    GradientEstimator est(o);
    for (int k = 0; k < 20000; ++k) {
      const ParameterVector phi = (ParameterVector(2) << n(rng), n(rng)).finished();
      est.update(n(rng) * 100.0, phi, 1e-2);
      ASSERT_TRUE(est.contains(est.estimate())) << est.estimate().transpose();
    }
  }
}

TEST(GradientEstimator, SeedProjectionStopsAtTheBound) {
  GradientEstimatorOptions o;
  o.gamma = ParameterVector::Constant(1, 10.0);
  o.initial = ParameterVector::Constant(1, 175.0);
  o.lower = ParameterVector::Constant(1, 100.0);
  o.upper = ParameterVector::Constant(1, 250.0);
  o.alpha = 1.0;
  o.sigma = 0.0;
  o.dead_zone = 0.0;
  GradientEstimator est(o);
  const ParameterVector phi = ParameterVector::Constant(1, 1.0);
  for (int k = 0; k < 100000; ++k) est.update(400.0, phi, 1e-2);  // data says m = 400
  EXPECT_EQ(est.estimate()(0), 250.0);
  EXPECT_EQ(est.rate(est.estimate(), 400.0, phi)(0), 0.0);
  // Inward motion allowed, at the unprojected rate gamma (z - theta) / (1 + alpha):
  // 10 (100 - 250) / 2 = -750.
  EXPECT_DOUBLE_EQ(est.rate(est.estimate(), 100.0, phi)(0), -750.0);
}

TEST(GradientEstimator, DeadZoneAndLeakageBoundTheDriftUnderNoise) {
  GradientEstimatorOptions o = box_options(1);
  o.lower(0) = -1e6;
  o.upper(0) = 1e6;
  o.dead_zone = 0.2;
  GradientEstimator est(o);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> noise(-0.1, 0.1);
  const ParameterVector phi = ParameterVector::Constant(1, 1e-3);  // no excitation
  for (int k = 0; k < 100000; ++k) est.update(noise(rng), phi, 1e-2);
  EXPECT_EQ(est.estimate()(0), 1.0);  // noise below the dead zone: no adaptation at all
  o.dead_zone = 0.0;
  o.sigma = 0.5;
  GradientEstimator leaky(o);
  for (int k = 0; k < 100000; ++k) leaky.update(noise(rng) + 5.0, phi, 1e-2);
  EXPECT_NEAR(leaky.estimate()(0), 1.0, 0.05);  // leakage holds it near the prior
}

TEST(GradientEstimator, FreezingStopsAdaptation) {
  GradientEstimator est(box_options(1));
  est.set_frozen(true);
  est.update(3.0, ParameterVector::Constant(1, 1.0), 1.0);
  EXPECT_EQ(est.estimate()(0), 1.0);
}

TEST(GradientEstimator, RefusesBadOptions) {
  auto bad = [](auto mutate) {
    GradientEstimatorOptions o = box_options(2);
    mutate(o);
    try {
      GradientEstimator e(o);
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(bad([](auto& o) { o.gamma(1) = 0.0; }).find("estimator.gamma: entry 1"), std::string::npos);
  EXPECT_NE(bad([](auto& o) { o.initial(0) = 10.0; }).find("initial"), std::string::npos);
  EXPECT_NE(bad([](auto& o) { o.lower(0) = 5.0; }).find("estimator.lower: entry 0"), std::string::npos);
  EXPECT_NE(bad([](auto& o) { o.sigma = -1.0; }).find("sigma"), std::string::npos);
  EXPECT_NE(bad([](auto& o) { o.initial = ParameterVector::Zero(3); }).find("initial"), std::string::npos);
  EXPECT_EQ(bad([](auto&) {}), "");
}

}  // namespace
}  // namespace mobman
