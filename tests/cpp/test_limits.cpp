// Every saturating, projecting and normalising block at and beyond its
// limits, against hand-computed values (issue 23: none of these expectations
// comes from the function under test): the drive's current loop and I^2 t
// limiter, the drive stage, the gradient estimator's normalisation, leakage,
// dead zone, box and ball projection, the ground resistance against a
// second formulation (world-frame contact velocities, statics, power), and
// the loop's sub-step times.
#include <gtest/gtest.h>

#include <cmath>

#include "mobman/base/electric_drive.hpp"
#include "mobman/base/wheel_friction.hpp"
#include "mobman/control/adaptive/gradient_estimator.hpp"
#include "mobman/control/base/drive_stage.hpp"
#include "mobman/io/number_table.hpp"
#include "mobman/sim/loop.hpp"

namespace mobman {
namespace {

const BaseParams& rmp400() {
  static const BaseParams p = [] {
    std::string f = MOBMAN_LWA3_URDF;
    return load_base_params(f.substr(0, f.find_last_of('/') + 1) + "rmp400.toml");
  }();
  return p;
}

ParameterVector vec(std::initializer_list<double> v) {
  ParameterVector x(static_cast<int>(v.size()));
  int i = 0;
  for (double e : v) x(i++) = e;
  return x;
}

// ------------------------------------------------------------ drive
// rmp400: k_e n = 0.071 * 24 = 1.704 V s/rad per motor, R_a = 0.2, L_a = 5e-4,
// V_bat = 72 V; at a 300 rad/s current bandwidth K_p = 2 L_a 300 = 0.3 V/A,
// K_i = 2 R_a 300 = 120 V/(A s), the side EMF 2 k_e n = 3.408 V s/rad.
TEST(DriveLimits, CurrentLoopBelowTheBatteryIsThePiLaw) {
  CurrentController cc(rmp400(), 300.0);
  const Eigen::Vector2d u1 = cc.step({20.0, -10.0}, {0.0, 0.0}, {5.0, -3.0}, 1e-3);
  // 3.408 * 5 + 0.3 * 20 + 120 * (1e-3 * 20) = 25.44
  EXPECT_NEAR(u1(0), 25.44, 1e-12);
  EXPECT_NEAR(u1(1), -3.408 * 3 - 0.3 * 10 - 120 * 1e-2, 1e-12);
  // The integral holds 1e-3 * 20: 17.04 + 6 + 120 * 0.04 = 27.84.
  EXPECT_NEAR(cc.step({20.0, -10.0}, {0.0, 0.0}, {5.0, -3.0}, 1e-3)(0), 27.84, 1e-12);
}

TEST(DriveLimits, CurrentLoopSaturatesAtTwiceTheBatteryWithoutWindUp) {
  const BaseParams& p = rmp400();
  CurrentController cc(p, 300.0);
  // raw 0.3 * 1000 + 120 * 1 = 420 V > 2 * 72 V: exactly the battery, both signs.
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector2d u = cc.step({1000.0, -1000.0}, {0.0, 0.0}, {0.0, 0.0}, 1e-3);
    ASSERT_EQ(u(0), 2 * p.battery_voltage);
    ASSERT_EQ(u(1), -2 * p.battery_voltage);
  }
  EXPECT_EQ(side_voltage_limit(p), 144.0);
  // Anti-windup: the 50 clamped periods added nothing to the integral, so a
  // zero error now gives the EMF feed-forward alone (3.408 * 2 V).
  const Eigen::Vector2d u = cc.step({7.0, 7.0}, {7.0, 7.0}, {2.0, 2.0}, 1e-3);
  EXPECT_NEAR(u(0), 3.408 * 2, 1e-12);
  EXPECT_NEAR(u(1), 3.408 * 2, 1e-12);
  // Just below the limit the output is not clamped and the integral grows.
  CurrentController at(p, 300.0);
  const double e = 144.0 / (0.3 + 120 * 1e-3) * (1 - 1e-9);  // raw = (K_p + K_i dt) e = 144 V - 1.4e-7 V
  EXPECT_NEAR(at.step({e, 0.0}, {0.0, 0.0}, {0.0, 0.0}, 1e-3)(0), 144.0, 1e-6);
  EXPECT_NEAR(at.step({0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, 1e-3)(0), 120 * 1e-3 * e, 1e-9);
}

TEST(DriveLimits, ArmatureEquationsByHand) {
  const BaseParams& p = rmp400();
  // (3.71): (10 - 2 * 0.2 * 5 - 2 * 1.704 * 2) / (2 * 5e-4) = 1184 A/s
  EXPECT_NEAR(current_rate(p, {10.0, 0.0}, {5.0, 0.0}, {2.0, 0.0})(0), 1184.0, 1e-9);
  // (3.70): 2 n k_t i = 3.408 N m/A
  EXPECT_NEAR(side_torques(p, {10.0, -1.0})(0), 34.08, 1e-12);
  EXPECT_NEAR(side_torques(p, {10.0, -1.0})(1), -3.408, 1e-12);
}

// peak 70 A, continuous 24 A, 2 s: budget (70^2 - 24^2) 2 = 8648 A^2 s.
TEST(DriveLimits, CurrentLimiterFoldsBackLinearlyInTheUsedBudget) {
  CurrentLimiter lim(rmp400());
  EXPECT_EQ(lim.limit()(0), 70.0);
  lim.update({70.0, 24.0}, 0.5);  // 0.5 * 4324 = 2162 used: a quarter of the budget
  EXPECT_NEAR(lim.used()(0), 2162.0, 1e-9);
  EXPECT_EQ(lim.used()(1), 0.0);  // the continuous current uses nothing
  EXPECT_NEAR(lim.limit()(0), 70.0 - 46.0 * 0.25, 1e-12);
  EXPECT_EQ(lim.limit()(1), 70.0);
  // Beyond the budget: the continuous current exactly, not below.
  for (int k = 0; k < 10; ++k) lim.update({70.0, 70.0}, 1.0);
  EXPECT_EQ(lim.used()(0), 8648.0);
  EXPECT_EQ(lim.limit()(0), 24.0);
  // Cooling stops at a cold drive: no credit below zero.
  lim.update({0.0, 0.0}, 1e3);
  EXPECT_EQ(lim.used()(0), 0.0);
  EXPECT_EQ(lim.limit()(0), 70.0);
  lim.update({70.0, 0.0}, 0.5);
  EXPECT_NEAR(lim.limit()(0), 58.5, 1e-12);
}

TEST(DriveLimits, DriveStageClampsTheCurrentReferenceAtTheLimit) {
  const BaseParams& p = rmp400();
  DriveStage d(p, 300.0);
  const double k = 2 * 24 * 0.071;  // side torque per amp, 3.408 N m/A
  d.step({k * 30.0, -k * 100.0}, {0.0, 0.0}, {0.0, 0.0}, 1e-3);
  EXPECT_NEAR(d.current_reference()(0), 30.0, 1e-12);
  EXPECT_EQ(d.current_reference()(1), -70.0);  // -100 A asked, the peak allowed
  EXPECT_TRUE(d.saturated());
  EXPECT_EQ(d.torque_demand()(1), -k * 100.0);
  d.reset();
  d.step({k * 69.999, -k * 69.999}, {0.0, 0.0}, {0.0, 0.0}, 1e-3);  // just inside: not clamped
  EXPECT_FALSE(d.saturated());
  EXPECT_NEAR(d.current_reference()(1), -69.999, 1e-12);
  d.step({k * 70.001, 0.0}, {0.0, 0.0}, {0.0, 0.0}, 1e-3);  // just beyond
  EXPECT_TRUE(d.saturated());
  EXPECT_EQ(d.current_reference()(0), 70.0);
}

// ------------------------------------------------------- estimator
GradientEstimatorOptions unbounded(const ParameterVector& gamma, double alpha) {
  GradientEstimatorOptions o;
  o.gamma = gamma;
  o.initial = ParameterVector::Zero(gamma.size());
  o.alpha = alpha;
  o.sigma = 0.0;
  o.dead_zone = 0.0;
  return o;
}

// theta = (1, -2), phi = (3, 4): theta^T phi = -5, |phi|^2 = 25; alpha = 0.3:
// m_s^2 = 8.5, z = 7: eps = 12 / 8.5.
TEST(EstimatorLimits, NormalisationWithAlphaAndALargeRegressor) {
  const GradientEstimator est(unbounded(vec({2.0, 0.5}), 0.3));
  const ParameterVector theta = vec({1.0, -2.0}), phi = vec({3.0, 4.0});
  const double eps = 12.0 / 8.5;
  EXPECT_NEAR(est.normalized_error(theta, 7.0, phi), eps, 1e-15);
  const ParameterVector r = est.rate(theta, 7.0, phi);
  EXPECT_NEAR(r(0), 2.0 * 3.0 * eps, 1e-14);
  EXPECT_NEAR(r(1), 0.5 * 4.0 * eps, 1e-14);
  // Two measurements: columns (3, 4) and (1, 0), z = (7, 2); |Phi|_F^2 = 26,
  // m_s^2 = 8.8, eps = (12, 1) / 8.8, Phi eps = (37, 48) / 8.8.
  RegressorColumns Phi(2, 2);
  Phi << 3.0, 1.0, 4.0, 0.0;
  MeasurementVector z(2);
  z << 7.0, 2.0;
  const ParameterVector r2 = est.rate(theta, z, Phi);
  EXPECT_NEAR(r2(0), 2.0 * 37.0 / 8.8, 1e-14);
  EXPECT_NEAR(r2(1), 0.5 * 48.0 / 8.8, 1e-14);
  // alpha = 0: no normalisation at all.
  const GradientEstimator raw(unbounded(vec({2.0, 0.5}), 0.0));
  EXPECT_NEAR(raw.rate(theta, 7.0, phi)(0), 2.0 * 3.0 * 12.0, 1e-12);
}

TEST(EstimatorLimits, LeakagePullsTowardsThePrior) {
  GradientEstimatorOptions o = unbounded(vec({2.0, 0.5}), 0.3);
  o.sigma = 0.4;
  o.initial = vec({0.5, 0.5});
  const GradientEstimator est(o);
  const double eps = 12.0 / 8.5;
  const ParameterVector r = est.rate(vec({1.0, -2.0}), 7.0, vec({3.0, 4.0}));
  EXPECT_NEAR(r(0), 2.0 * (3.0 * eps - 0.4 * 0.5), 1e-14);
  EXPECT_NEAR(r(1), 0.5 * (4.0 * eps + 0.4 * 2.5), 1e-14);
}

TEST(EstimatorLimits, DeadZoneOnTheNormalisedError) {
  GradientEstimatorOptions o = unbounded(vec({2.0, 0.5}), 0.3);
  o.dead_zone = 0.5;
  const GradientEstimator est(o);
  const ParameterVector theta = vec({1.0, -2.0}), phi = vec({3.0, 4.0});
  // |eps m_s| = 12 / sqrt(8.5) > 0.5: eps shrinks by 0.5 / m_s.
  const double eps = 12.0 / 8.5 - 0.5 / std::sqrt(8.5);
  EXPECT_NEAR(est.rate(theta, 7.0, phi)(0), 6.0 * eps, 1e-13);
  // z - theta^T phi = 1.4: |eps m_s| = 1.4 / sqrt(8.5) = 0.48 <= 0.5: nothing.
  EXPECT_EQ(est.rate(theta, -3.6, phi)(0), 0.0);
  // rate_for_error: the dead zone on |error| itself, no normalisation.
  EXPECT_NEAR(est.rate_for_error(theta, 2.0, phi)(0), 2.0 * 3.0 * 1.5, 1e-14);
  EXPECT_NEAR(est.rate_for_error(theta, -2.0, phi)(1), -0.5 * 4.0 * 1.5, 1e-14);
  EXPECT_EQ(est.rate_for_error(theta, 0.5, phi)(0), 0.0);
}

TEST(EstimatorLimits, BoxFacesStopOnlyOutwardMotion) {
  GradientEstimatorOptions o = unbounded(vec({1.0}), 0.0);
  o.initial = vec({1.0});
  o.lower = vec({0.5});
  o.upper = vec({4.0});
  const GradientEstimator est(o);
  const ParameterVector phi = vec({1.0});
  EXPECT_EQ(est.rate(vec({0.5}), 0.0, phi)(0), 0.0);     // outwards through the lower face
  EXPECT_EQ(est.rate(vec({0.5}), 2.5, phi)(0), 2.0);     // inwards
  EXPECT_EQ(est.rate(vec({4.0}), 5.0, phi)(0), 0.0);     // outwards through the upper face
  EXPECT_EQ(est.rate(vec({4.0}), 1.0, phi)(0), -3.0);    // inwards
  EXPECT_EQ(est.rate(vec({2.0}), 5.0, phi)(0), 3.0);     // inside: the raw law
  EXPECT_EQ(est.project(vec({7.0}))(0), 4.0);
  EXPECT_EQ(est.project(vec({-7.0}))(0), 0.5);
}

// Ball |theta| <= 1 around 0, Gamma = diag(2, 0.5), alpha = 0, phi = (1, 1).
// On the boundary at theta = (0.6, 0.8), z = 2.4: eps = 1, raw y = (2, 0.5),
// grad^T y = 1.6 > 0, Gamma grad = (1.2, 0.4), grad^T Gamma grad = 1.04:
// y - Gamma grad (1.6 / 1.04) = (2 - 24/13, 1/2 - 8/13) = (2/13, -3/26).
TEST(EstimatorLimits, BallProjectionRemovesTheOutwardComponentInTheGammaMetric) {
  GradientEstimatorOptions o = unbounded(vec({2.0, 0.5}), 0.0);
  o.ball_center = vec({0.0, 0.0});
  o.ball_radius = 1.0;
  const GradientEstimator est(o);
  const ParameterVector phi = vec({1.0, 1.0});
  const ParameterVector r = est.rate(vec({0.6, 0.8}), 2.4, phi);
  EXPECT_NEAR(r(0), 2.0 / 13.0, 1e-15);
  EXPECT_NEAR(r(1), -3.0 / 26.0, 1e-15);
  // Inwards on the boundary (z = 0.4, eps = -1) and anywhere inside: the raw law.
  const ParameterVector in = est.rate(vec({0.6, 0.8}), 0.4, phi);
  EXPECT_NEAR(in(0), -2.0, 1e-15);  // eps = 0.4 - 1.4 to rounding
  EXPECT_NEAR(in(1), -0.5, 1e-15);
  const ParameterVector inside = est.rate(vec({0.3, 0.4}), 1.7, phi);
  EXPECT_NEAR(inside(0), 2.0, 1e-15);
  EXPECT_NEAR(inside(1), 0.5, 1e-15);
  // project(): the radial projection onto the sphere; a point inside is kept.
  const ParameterVector p = est.project(vec({3.0, 4.0}));
  EXPECT_NEAR(p(0), 0.6, 1e-12);
  EXPECT_NEAR(p(1), 0.8, 1e-12);
  EXPECT_EQ(est.project(vec({0.3, -0.4})), vec({0.3, -0.4}));
  // The same with theta(0) off the centre (the fallback along the segment to
  // theta(0) would land elsewhere on the sphere).
  GradientEstimatorOptions off = o;
  off.initial = vec({0.5, 0.0});
  const ParameterVector po = GradientEstimator(off).project(vec({3.0, 4.0}));
  EXPECT_NEAR(po(0), 0.6, 1e-12);
  EXPECT_NEAR(po(1), 0.8, 1e-12);
  // Ball and box together: (3, 4) -> box (1, 0.5) -> sphere (2, 1)/sqrt(5), inside the box.
  o.lower = vec({-1.0, -1.0});
  o.upper = vec({1.0, 0.5});
  const ParameterVector q = GradientEstimator(o).project(vec({3.0, 4.0}));
  EXPECT_NEAR(q(0), 2.0 / std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(q(1), 1.0 / std::sqrt(5.0), 1e-12);
  EXPECT_FALSE(est.contains(vec({0.6, 0.8 + 1e-9})));
  EXPECT_TRUE(est.contains(vec({0.6, 0.8})));
}

TEST(EstimatorLimits, UpdateIsOneProjectedEulerStep) {
  GradientEstimatorOptions o = unbounded(vec({2.0, 0.5}), 0.3);
  o.initial = vec({1.0, -2.0});
  GradientEstimator est(o);
  est.update(7.0, vec({3.0, 4.0}), 0.01);
  const double eps = 12.0 / 8.5;
  EXPECT_NEAR(est.estimate()(0), 1.0 + 0.01 * 6.0 * eps, 1e-15);
  EXPECT_NEAR(est.estimate()(1), -2.0 + 0.01 * 2.0 * eps, 1e-15);
}

// ------------------------------------------------- ground resistance
// The second formulation: contact-point velocities by differencing the
// points' world positions along the rigid motion, normal loads from the
// statics of the base, per-wheel forces with the smooth sign written out.
struct WheelForces {
  double fs[4], fl[4], vs[4], vl[4], px[4], py[4];
};

WheelForces by_hand(const BaseParams& p, double v_x, double v_y, double omega) {
  const double a = p.rear_axle, b = p.front_axle, c = p.half_track, th = 0.7, h = 1e-5;
  WheelForces w{};
  const double px[4] = {-a, b, b, -a}, py[4] = {c, c, -c, -c};  // wheels 1..4 (rmp400.toml)
  // Statics: 2 N_rear + 2 N_front = m g, a N_rear = b N_front.
  const double n_rear = p.mass * p.gravity * b / (2 * (a + b)), n_front = p.mass * p.gravity * a / (2 * (a + b));
  const double N[4] = {n_rear, n_front, n_front, n_rear};
  auto world = [&](int i, double t) {  // contact point i at time t
    const double ang = th + omega * t;
    const double X = (std::cos(th) * v_x - std::sin(th) * v_y) * t, Y = (std::sin(th) * v_x + std::cos(th) * v_y) * t;
    // first-order position of the CoM; the rotation exact: the difference is the velocity at t = 0
    return Eigen::Vector2d(X + std::cos(ang) * px[i] - std::sin(ang) * py[i],
                           Y + std::sin(ang) * px[i] + std::cos(ang) * py[i]);
  };
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d vw = (world(i, h) - world(i, -h)) / (2 * h);
    w.vs[i] = std::cos(th) * vw.x() + std::sin(th) * vw.y();
    w.vl[i] = -std::sin(th) * vw.x() + std::cos(th) * vw.y();
    w.fs[i] = p.mu_longitudinal * N[i] * 2 / M_PI * std::atan(p.smooth_sign_gain * w.vs[i]);
    w.fl[i] = p.mu_lateral * N[i] * 2 / M_PI * std::atan(p.smooth_sign_gain * w.vl[i]);
    w.px[i] = px[i], w.py[i] = py[i];
  }
  return w;
}

TEST(GroundResistanceOracle, SumsMomentAndPowerOfTheWheelForces) {
  BaseParams p = rmp400();
  p.rear_axle = 0.2, p.front_axle = 0.4;  // unequal loads
  for (const Eigen::Vector3d v : {Eigen::Vector3d(0.5, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 1.0),
                                  Eigen::Vector3d(0.3, -0.05, 0.4), Eigen::Vector3d(-0.02, 0.01, -0.03)}) {
    const GroundResistance g = ground_resistance(p, v(0), v(1), v(2));
    const WheelForces w = by_hand(p, v(0), v(1), v(2));
    double fs = 0, fl = 0, mz = 0, power = 0;
    for (int i = 0; i < 4; ++i) {
      fs += w.fs[i], fl += w.fl[i];
      mz += w.px[i] * w.fl[i] - w.py[i] * w.fs[i];  // z of r x F
      power += w.fs[i] * w.vs[i] + w.fl[i] * w.vl[i];
    }
    EXPECT_NEAR(g.longitudinal, fs, 1e-6) << v.transpose();
    EXPECT_NEAR(g.lateral, fl, 1e-6) << v.transpose();
    EXPECT_NEAR(g.moment, mz, 1e-6) << v.transpose();
    // The resistance's power on the body velocity is the wheels' dissipation.
    EXPECT_NEAR(g.longitudinal * v(0) + g.lateral * v(1) + g.moment * v(2), power, 1e-6) << v.transpose();
  }
  // Far beyond the smooth sign's knee: Coulomb, mu m g in total.
  const GroundResistance fast = ground_resistance(p, 100.0, 0.0, 0.0);
  EXPECT_NEAR(fast.longitudinal / (p.mu_longitudinal * p.mass * p.gravity), 1.0, 1e-4);
  EXPECT_EQ(fast.lateral, 0.0);
  const Eigen::Vector4d N = wheel_normal_loads(p);
  EXPECT_NEAR(N.sum(), p.mass * p.gravity, 1e-9);
  EXPECT_NEAR(p.rear_axle * (N(0) + N(3)), p.front_axle * (N(1) + N(2)), 1e-9);
}

// ----------------------------------------------------- loop timing
// x' = cos(t): each sub-step must be evaluated at its own time.
struct Clock {
  using State = Eigen::Matrix<double, 1, 1>;
  using Input = State;
  using Measurement = State;
  static constexpr int kPositions = 0;
  State derivative(const State&, const Input&, double t) const noexcept { return State::Constant(std::cos(t)); }
  Measurement measure(const State& x) const noexcept { return x; }
};
struct Still {
  using Sample = double;
  double sample(double) const noexcept { return 0.0; }
};
struct Zero {
  double last_t = -1;
  Clock::Input step(const Clock::Measurement&, double, double t) noexcept {
    last_t = t;
    return Clock::Input::Zero();
  }
};

TEST(LoopTiming, SubStepsAreEvaluatedAtTheirOwnTimes) {
  for (int substeps : {1, 4}) {
    sim::LoopSettings s;
    s.t0 = 0.3;
    s.dt = 0.1;
    s.steps = 30;
    s.substeps = substeps;
    Zero ctl;
    Clock::State x = Clock::State::Zero();
    const auto res = sim::run_loop(Clock{}, ctl, Still{}, x, s, [](auto&&...) noexcept {});
    EXPECT_EQ(res.steps_done, 30);
    EXPECT_NEAR(ctl.last_t, 0.3 + 29 * 0.1, 1e-12);
    // RK4 at h = 0.1 / substeps: error ~ 1e-7 h^4-scaled; a shift by h is ~h.
    EXPECT_NEAR(x(0), std::sin(3.3) - std::sin(0.3), 1e-6) << substeps;
  }
}

}  // namespace
}  // namespace mobman
