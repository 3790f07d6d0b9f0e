// The online mu-slip estimate and its peak (control/traction/mu_slip_estimator.hpp,
// docs/traction.md "Peak-seeking slip limit"). The truth: a wheel whose slip
// sweeps a triangle at a constant ground speed on a Burckhardt road, its
// torque from the wheel dynamics with the tyre model's force.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mobman/base/tyre_model.hpp"
#include "mobman/control/traction/mu_slip_estimator.hpp"
#include "mobman/model/model_error.hpp"

namespace mobman {
namespace {

// A geometric grid of c2 from 20 to 320 that holds none of the published sets' c2 (23.99 .. 306.39).
MuSlipEstimatorOptions options() {
  MuSlipEstimatorOptions o;
  o.filter_time = 0.02;
  o.forgetting = 0.999;
  o.covariance_initial = 1.0;
  o.covariance_bound = 10.0;
  o.shapes = ParameterVector(8);
  for (int j = 0; j < 8; ++j) o.shapes(j) = 20.0 * std::pow(16.0, j / 7.0);
  o.prior = ParameterVector(2);
  o.prior << 1.2801, 0.52;
  o.slip_dead_zone = 0.005;
  o.peak_lower = 0.02;
  o.peak_upper = 0.3;
  o.limit_fraction = 0.6;
  return o;
}

constexpr double kV = 5.0, kR = 0.3, kJ = 1.0, kB = 0.05, kFz = 3000.0;
const WheelDynamics kWheel{kJ, kB, kR};

// Slip triangle 0 -> peak -> 0 over `period` at ground speed kV: kappa, its rate, omega = v / (R (1 - kappa)).
struct Sweep {
  double peak, period;
  double kappa(double t) const {
    const double ph = std::fmod(t, period) / period;
    return peak * (ph < 0.5 ? 2 * ph : 2 - 2 * ph);
  }
  double rate(double t) const { return 2 * peak / period * (std::fmod(t, period) < 0.5 * period ? 1 : -1); }
  double omega(double t) const { return kV / (kR * (1 - kappa(t))); }
  // J_w omega' + R F_z mu(kappa) + b omega.
  double torque(const TyreModel& tyre, double t) const {
    const double k = kappa(t);
    return kJ * kV * rate(t) / (kR * (1 - k) * (1 - k)) + kR * kFz * tyre.mu(k) + kB * omega(t);
  }
};

MuSlipEstimate run_sweep(MuSlipEstimator& est, const TyreModel& tyre, const Sweep& sweep, double duration,
                         double dt) {
  est.reset(sweep.omega(0.0));
  const int n = static_cast<int>(std::lround(duration / dt));
  for (int k = 1; k <= n; ++k) {
    const double t = k * dt;
    // The torque over the last period by its midpoint (the estimator takes it as held).
    est.update(sweep.omega(t), sweep.torque(tyre, t - 0.5 * dt), kFz, sweep.kappa(t));
  }
  return est.estimate();
}

TEST(MuSlipEstimator, PeakConvergesOnEveryRoadSet) {
  // Stated tolerance: the peak slip within 0.01 and the peak mu within 3 % of the published ones, with c2
  // from a grid that misses every set's (the shape's error), two sweeps 0 -> 0.4 -> 0 in 4 s.
  for (const char* road : {"dry_asphalt", "wet_asphalt", "concrete", "snow"}) {
    const TyreModel tyre = TyreModel::burckhardt(TyreModel::road(road));
    MuSlipEstimator est(options(), kWheel, 1e-3);
    const MuSlipEstimate e = run_sweep(est, tyre, {0.4, 4.0}, 8.0, 1e-3);
    std::printf("%s: s* %.4f (%.4f), mu* %.4f (%.4f), c2 %.1f\n", road, e.peak_slip, tyre.peak_slip(), e.peak_mu,
                tyre.peak_mu(), options().shapes(e.shape));
    EXPECT_NEAR(e.peak_slip, tyre.peak_slip(), 0.01) << road;
    EXPECT_NEAR(e.peak_mu, tyre.peak_mu(), 0.03 * tyre.peak_mu()) << road;
    EXPECT_DOUBLE_EQ(e.slip_limit, 0.6 * e.peak_slip);
  }
  // Ice (c3 = 0) has no interior peak: mu* within 0.002 of its sup 0.05, s* where the curve is flat
  // (within 0.1 % of the sup from 0.03 on).
  const TyreModel ice = TyreModel::burckhardt(TyreModel::road("ice"));
  MuSlipEstimator est(options(), kWheel, 1e-3);
  const MuSlipEstimate e = run_sweep(est, ice, {0.4, 4.0}, 8.0, 1e-3);
  EXPECT_NEAR(e.peak_mu, 0.05, 0.002);
  EXPECT_GE(e.peak_slip, 0.03);
}

TEST(MuSlipEstimator, ForceFromTheWheelDynamics) {
  // mu_hat = F_x / F_z of the filtered wheel equation: on the sweep's straight parts it is the tyre's mu at
  // the filtered slip, to the filter's second-order error.
  const TyreModel tyre = TyreModel::burckhardt(TyreModel::road("wet_asphalt"));
  MuSlipEstimator est(options(), kWheel, 1e-3);
  const Sweep sweep{0.4, 4.0};
  run_sweep(est, tyre, sweep, 0.7, 1e-3);  // up the rising side, > 10 T after the start
  EXPECT_NEAR(est.estimate().mu, tyre.mu(est.estimate().slip), 2e-3);
  EXPECT_NEAR(est.estimate().slip, sweep.kappa(0.7 - 0.02), 1e-4);  // kappa_f lags by T
}

TEST(MuSlipEstimator, FilteredDerivativeHasNoLagError) {
  // An accelerating wheel at a constant slip: omega ramps, the force is constant, and the inertia term
  // J_w omega' is 2 % of R F_x. The ends' mean keeps omega_f's lag at T as tau_f's, so mu_hat is exact to
  // 3e-6; the end value alone would make omega'_f 2.5 % (h / 2T) low, an error of 3e-4 in mu_hat.
  const TyreModel tyre = TyreModel::burckhardt(TyreModel::road("dry_asphalt"));
  const double kappa = 0.1, accel = 3.0, dt = 1e-3;  // [m/s^2]
  const auto omega = [&](double t) { return (1.0 + accel * t) / (kR * (1 - kappa)); };
  MuSlipEstimator est(options(), kWheel, dt);
  est.reset(omega(0.0));
  for (int k = 1; k <= 1000; ++k) {
    const double t = k * dt, tm = t - 0.5 * dt;
    const double tau = kJ * accel / (kR * (1 - kappa)) + kR * kFz * tyre.mu(kappa) + kB * omega(tm);
    est.update(omega(t), tau, kFz, kappa);
  }
  EXPECT_NEAR(est.estimate().mu, tyre.mu(kappa), 3e-6);
}

TEST(MuSlipEstimator, NoForgettingConvergesToo) {
  MuSlipEstimatorOptions o = options();
  o.forgetting = 1.0;
  const TyreModel tyre = TyreModel::burckhardt(TyreModel::road("dry_asphalt"));
  MuSlipEstimator est(o, kWheel, 1e-3);
  EXPECT_NEAR(run_sweep(est, tyre, {0.4, 4.0}, 8.0, 1e-3).peak_slip, tyre.peak_slip(), 0.01);
}

TEST(MuSlipEstimator, ExcitationFreeKeepsTheCovarianceBounded) {
  MuSlipEstimatorOptions o = options();
  o.forgetting = 0.9;  // far stronger forgetting than the data file's
  // Below the dead zone (a rolling wheel): no update at all, the prior stays.
  {
    MuSlipEstimator est(o, kWheel, 1e-3);
    est.reset(10.0);
    for (int k = 0; k < 100000; ++k) est.update(10.0, kB * 10.0, kFz, 0.0);
    for (int j = 0; j < est.shapes(); ++j) {
      EXPECT_DOUBLE_EQ(est.covariance_trace(j), 2.0 * o.covariance_initial);
      EXPECT_TRUE(est.parameters(j) == Eigen::Vector2d(1.2801, 0.52));
    }
    EXPECT_NEAR(est.estimate().peak_slip, std::log(1.2801 * o.shapes(0) / 0.52) / o.shapes(0), 1e-12);
  }
  // One constant slip above the dead zone: phi never changes direction, so the forgetting inflates P
  // along the unexcited direction by 1 / lambda a period (10^4575 after 1e5 periods); the bound holds it.
  const TyreModel tyre = TyreModel::burckhardt(TyreModel::road("dry_asphalt"));
  MuSlipEstimator est(o, kWheel, 1e-3);
  const double kappa = 0.05, omega = kV / (kR * (1 - kappa));
  est.reset(omega);
  for (int k = 0; k < 100000; ++k) est.update(omega, kR * kFz * tyre.mu(kappa) + kB * omega, kFz, kappa);
  for (int j = 0; j < est.shapes(); ++j) {
    EXPECT_LE(est.covariance_trace(j), o.covariance_bound * (1 + 1e-12));
    EXPECT_GT(est.covariance_trace(j), 0.5 * o.covariance_bound);  // the bound was what held it
    EXPECT_TRUE(est.parameters(j).allFinite());
  }
  // The one point is fitted, and the peak stays in its bounds.
  EXPECT_NEAR(est.estimate().mu, tyre.mu(kappa), 1e-6);
  EXPECT_GE(est.estimate().peak_slip, o.peak_lower);
  EXPECT_LE(est.estimate().peak_slip, o.peak_upper);
}

TEST(MuSlipEstimator, PeakBoundsAndDegenerateCurves) {
  MuSlipEstimatorOptions o = options();
  o.shapes = ParameterVector::Constant(1, 30.0);
  // A prior without fall (c3 = 0) only rises: s* at the upper bound.
  o.prior << 0.5, 0.0;
  EXPECT_DOUBLE_EQ(MuSlipEstimator(o, kWheel, 1e-3).estimate().peak_slip, o.peak_upper);
  // A curve falling from zero (c1 c2 <= c3): the lower bound.
  o.prior << 0.01, 1.0;
  EXPECT_DOUBLE_EQ(MuSlipEstimator(o, kWheel, 1e-3).estimate().peak_slip, o.peak_lower);
  // A peak beyond the bounds is bounded.
  o.prior << 1.0, 1e-6;
  EXPECT_DOUBLE_EQ(MuSlipEstimator(o, kWheel, 1e-3).estimate().peak_slip, o.peak_upper);
  // No load (a lifted wheel): no update, no NaN.
  MuSlipEstimator est(options(), kWheel, 1e-3);
  est.reset(5.0);
  for (int k = 0; k < 100; ++k) est.update(5.0 + k, 10.0, 0.0, 0.5);
  EXPECT_EQ(est.estimate().mu, 0.0);
  EXPECT_DOUBLE_EQ(est.covariance_trace(0), 2.0);
}

TEST(MuSlipEstimator, BadOptionsNameTheKey) {
  const auto message = [](MuSlipEstimatorOptions o, WheelDynamics w = kWheel, double dt = 1e-3) {
    try {
      MuSlipEstimator e(o, w, dt);
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  MuSlipEstimatorOptions o = options();
  const auto with = [&](auto set) {
    MuSlipEstimatorOptions c = o;
    set(c);
    return c;
  };
  EXPECT_NE(message(with([](auto& c) { c.forgetting = 0.0; })).find("estimator.forgetting"), std::string::npos);
  EXPECT_NE(message(with([](auto& c) { c.forgetting = 1.0 + 1e-12; })).find("estimator.forgetting"),
            std::string::npos);
  EXPECT_NE(message(with([](auto& c) { c.covariance_bound = 1.5; })).find("estimator.covariance_bound"),
            std::string::npos);
  EXPECT_NE(message(with([](auto& c) { c.peak_lower = 0.3; })).find("estimator.peak_lower"), std::string::npos);
  EXPECT_NE(message(with([](auto& c) { c.shapes = ParameterVector(); })).find("estimator.shapes"), std::string::npos);
  EXPECT_NE(message(with([](auto& c) { c.shapes = ParameterVector::Ones(9); })).find("estimator.shapes"),
            std::string::npos);
  EXPECT_NE(message(with([](auto& c) { c.shapes(2) = -1.0; })).find("estimator.shapes"), std::string::npos);
  EXPECT_NE(message(with([](auto& c) { c.limit_fraction = 0.0; })).find("estimator.limit_fraction"),
            std::string::npos);
  EXPECT_NE(message(with([](auto& c) { c.filter_time = 0.0; })).find("estimator.filter_time"), std::string::npos);
  EXPECT_NE(message(o, WheelDynamics{0.0, kB, kR}).find("wheel_inertia"), std::string::npos);
  EXPECT_NE(message(o, kWheel, 0.0).find("dt"), std::string::npos);
}

}  // namespace
}  // namespace mobman
