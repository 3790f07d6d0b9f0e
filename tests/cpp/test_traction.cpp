// Tyre models, slip, the wheel plant and the direct MRAC of a wheel's speed
// (docs/traction.md).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mobman/base/slip.hpp"
#include "mobman/base/tyre_model.hpp"
#include "mobman/experiments/traction.hpp"
#include "mobman/io/number_table.hpp"
#include "mobman/model/model_error.hpp"

namespace mobman {
namespace {

std::vector<TyreModel> all_models() {
  std::vector<TyreModel> m;
  for (const std::string& r : TyreModel::road_names()) m.push_back(TyreModel::burckhardt(TyreModel::road(r)));
  m.push_back(TyreModel::magic_formula({17.16, 1.401, 1.2005, 0.0}));
  m.push_back(TyreModel::magic_formula({10.0, 1.9, 1.0, 0.97}));
  m.push_back(TyreModel::unitire({0.9, 30.0, 18.0, 12.0, 0.3}));
  m.push_back(TyreModel::unitire({0.9, 30.0, 18.0, 12.0, -1.0}));
  return m;
}

TEST(Slip, RegularisedAtStandstill) {
  EXPECT_EQ(longitudinal_slip(0.0, 0.0, 0.1), 0.0);
  EXPECT_EQ(slip_angle(0.0, 0.0, 0.1), 0.0);
  EXPECT_TRUE(std::isfinite(longitudinal_slip(0.0, -0.0, 1e-300)));
  // Spinning on the spot: kappa = 1; locked while moving: kappa = -1.
  EXPECT_DOUBLE_EQ(longitudinal_slip(2.0, 0.0, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(longitudinal_slip(0.0, 2.0, 0.1), -1.0);
  // Below the floor the slip is the slip speed over the floor.
  EXPECT_DOUBLE_EQ(longitudinal_slip(0.03, 0.01, 0.1), 0.2);
  // In [-1, 1] while the wheel rolls the way the hub moves; up to 2 against it.
  for (double w : {-3.0, -0.01, 0.0, 0.5, 7.0})
    for (double v : {-3.0, 0.0, 0.02, 4.0}) {
      const double k = longitudinal_slip(w, v, 0.05);
      EXPECT_LE(std::abs(k), w * v >= 0.0 ? 1.0 : 2.0) << w << " " << v;
    }
}

TEST(Tyre, BurckhardtPeaksArePublished) {
  // Kiencke & Nielsen 7.1: peak mu and slip at the peak of Burckhardt's road sets.
  struct Case {
    const char* road;
    double mu, slip;
  };
  for (const Case& c : {Case{"dry_asphalt", 1.17, 0.17}, Case{"wet_asphalt", 0.80, 0.13}, Case{"snow", 0.19, 0.06}}) {
    const TyreModel t = TyreModel::burckhardt(TyreModel::road(c.road));
    EXPECT_NEAR(t.peak_mu(), c.mu, 0.005) << c.road;
    EXPECT_NEAR(t.peak_slip(), c.slip, 0.005) << c.road;
    // The closed form of the maximum: s* = ln(c1 c2 / c3) / c2.
    const BurckhardtParams p = TyreModel::road(c.road);
    EXPECT_NEAR(t.peak_slip(), std::log(p.c1 * p.c2 / p.c3) / p.c2, 1e-8) << c.road;
  }
  // Ice (c3 = 0) only rises: its sup 0.05 is reached at the end of [0, 1].
  const TyreModel ice = TyreModel::burckhardt(TyreModel::road("ice"));
  EXPECT_NEAR(ice.peak_mu(), 0.05, 1e-6);
  EXPECT_NEAR(ice.mu(0.03), 0.05, 1e-4);
}

TEST(Tyre, MagicFormulaPeakClosedForm) {
  // E = 0: C atan(B s*) = pi / 2, mu* = D.
  const TyreModel t = TyreModel::magic_formula({17.16, 1.401, 1.2005, 0.0});
  EXPECT_NEAR(t.peak_slip(), std::tan(M_PI / (2 * 1.401)) / 17.16, 1e-8);
  EXPECT_NEAR(t.peak_mu(), 1.2005, 1e-12);
  EXPECT_NEAR(t.stiffness(), 17.16 * 1.401 * 1.2005, 1e-12);
}

TEST(Tyre, InvariantsOfEveryModel) {
  for (const TyreModel& t : all_models()) {
    const std::string name = options::enum_name(t.kind());
    // Slope at zero = the stiffness (central difference).
    const double h = 1e-7;
    EXPECT_NEAR((t.mu(h) - t.mu(-h)) / (2 * h), t.stiffness(), 1e-4 * t.stiffness()) << name;
    for (double k = -1.0; k <= 1.0; k += 0.01) {
      EXPECT_DOUBLE_EQ(t.mu(-k), -t.mu(k)) << name;  // odd
      // Pure longitudinal slip: F_y = 0; F_x = F_z mu.
      const Eigen::Vector2d f = t.forces(k, 0.0, 2000.0);
      EXPECT_EQ(f.y(), 0.0) << name;
      EXPECT_NEAR(f.x(), 2000.0 * t.mu(k), 1e-9) << name;
      EXPECT_LE(std::abs(t.mu(k)), t.peak_mu() + 1e-12) << name;
      for (double a = -1.5; a <= 1.5; a += 0.1)
        for (double vs : {0.0, 3.0}) {
          const Eigen::Vector2d g = t.forces(k, a, 1500.0, vs);
          ASSERT_TRUE(g.allFinite()) << name;
          EXPECT_LE(g.norm(), t.friction_bound(vs) * 1500.0 * (1 + 1e-12)) << name << " " << k << " " << a;
          // Lateral odd symmetry.
          EXPECT_NEAR(t.forces(k, -a, 1500.0, vs).y(), -g.y(), 1e-9) << name;
        }
    }
    EXPECT_EQ(t.forces(0.3, 0.2, 0.0).norm(), 0.0) << name;   // no load, no force
    EXPECT_EQ(t.forces(0.3, 0.2, -5.0).norm(), 0.0) << name;  // lifted wheel
    EXPECT_EQ(t.forces(0.0, 0.0, 1000.0).norm(), 0.0) << name;
  }
}

TEST(Tyre, UniTireClosedForm) {
  const UniTireParams p{0.9, 30.0, 18.0, 12.0, 0.3};
  const TyreModel t = TyreModel::unitire(p);
  // Pure slip: F = mu F_z (1 - exp(-phi - E phi^2 - (E^2 + 1/12) phi^3)), phi = k_x kappa / mu.
  const double k = 0.05, phi = 18.0 * k / 0.9;
  EXPECT_NEAR(t.mu(k), 0.9 * (1 - std::exp(-phi - 0.3 * phi * phi - (0.09 + 1.0 / 12) * phi * phi * phi)), 1e-14);
  // The friction falls with the sliding speed: mu_0 / (1 + V_s / V_0); large slip saturates at it.
  EXPECT_NEAR(t.friction_bound(30.0), 0.45, 1e-15);
  EXPECT_NEAR(t.forces(1.0, 0.0, 1.0, 30.0).x(), 0.45, 1e-6);
  // Combined slip: the direction of (k_x kappa, k_y tan alpha).
  const Eigen::Vector2d f = t.forces(0.1, 0.1, 1000.0);
  EXPECT_NEAR(f.y() / f.x(), 12.0 * std::tan(0.1) / (18.0 * 0.1), 1e-12);
}

TEST(Tyre, BadParametersNameTheKey) {
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([] { TyreModel::burckhardt({0.0, 23.99, 0.52}); }).find("tyre.burckhardt.c1"), std::string::npos);
  EXPECT_NE(message([] { TyreModel::burckhardt({1.0, 1.0, 2.0}); }).find("tyre.burckhardt.c3"), std::string::npos);
  EXPECT_NE(message([] { TyreModel::magic_formula({10, 1.5, 1, 1.5}); }).find("tyre.magic_formula.e"),
            std::string::npos);
  EXPECT_NE(message([] { TyreModel::magic_formula({-1, 1.5, 1, 0}); }).find("tyre.magic_formula.b"),
            std::string::npos);
  EXPECT_NE(message([] { TyreModel::unitire({-0.9, 30, 18, 12, 0}); }).find("tyre.unitire.mu0"), std::string::npos);
  EXPECT_NE(message([] { TyreModel::unitire({0.9, 30, -18, 12, 0}); }).find("tyre.unitire.kx"), std::string::npos);
  EXPECT_NE(message([] { TyreModel::unitire({0.9, 30, 18, 12, 2}); }).find("tyre.unitire.ey"), std::string::npos);
  EXPECT_NE(message([] { TyreModel::road("gravel"); }).find("dry_asphalt"), std::string::npos);
  TyreOptions missing;
  missing.kind = TyreKind::kUniTire;
  EXPECT_NE(message([&] { TyreModel t(missing); }).find("tyre.unitire"), std::string::npos);
}

// The quarter vehicle of the scenario's single-wheel mode (python/mobman/data/traction.toml).
SingleWheelOptions single_wheel(WheelControlKind kind) {
  SingleWheelOptions o;
  o.simulation.duration = 30.0;
  o.simulation.dt = 1e-3;
  o.simulation.substeps = 4;
  QuarterVehicleOptions& p = o.plant;
  p.mass = 50.0;
  p.wheel_radius = 0.265;
  p.gravity = 9.81;
  p.wheel = {0.3, 0.05, 0.015, 1.2, 0.9, 0.6, 0.2, {}};
  p.wheel.tyre.burckhardt = TyreModel::road("dry_asphalt");
  p.road.phase_times = ParameterVector(3);
  p.road.phase_times << 0.0, 10.0, 20.0;
  p.road.phase_scales = ParameterVector(3);
  p.road.phase_scales << 1.0, 0.8 / 1.17, 0.19 / 1.17;
  p.road.left_scale = 1.0;
  p.road.left_time = std::numeric_limits<double>::infinity();
  p.road.left_x_min = -std::numeric_limits<double>::infinity();
  p.road.left_x_max = std::numeric_limits<double>::infinity();
  WheelControlOptions& c = o.controller;
  c.kind = kind;
  c.torque_limit = 119.0;
  const double j_grip = 0.3 + 50.0 * 0.265 * 0.265;
  c.mrac = {5.0, j_grip, 0.2, 1.5 * j_grip, 0.05, 0.265 * 50 * 9.81, 1.5, ParameterVector(4), 0.0, 0.0};
  c.mrac.gamma << 20.0, 20.0, 2.0, 2.0;
  c.pi = {j_grip, 5.0};
  o.reference = {WheelReferenceKind::kSpeed, 8.0, 3.0, 4.0, 3.0, 0.0};
  return o;
}

double rms_error_after(const sim::RunResult& r, double t0) {
  const auto& t = r.log.channel("t").data;
  const auto& w = r.log.channel("omega").data;
  const auto& m = r.log.channel("omega_m").data;
  double s = 0.0;
  int n = 0;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0) s += (w[k] - m[k]) * (w[k] - m[k]), ++n;
  return std::sqrt(s / n);
}

TEST(WheelMrac, TracksThroughRoadChangesBetterThanTheFrozenLaw) {
  const sim::RunResult adaptive = run_single_wheel(single_wheel(WheelControlKind::kMrac));
  const sim::RunResult frozen = run_single_wheel(single_wheel(WheelControlKind::kFrozen));
  const sim::RunResult pi = run_single_wheel(single_wheel(WheelControlKind::kPi));
  ASSERT_TRUE(adaptive.ok() && frozen.ok() && pi.ok());
  const double e_a = rms_error_after(adaptive, 25.0), e_f = rms_error_after(frozen, 25.0),
               e_p = rms_error_after(pi, 25.0);
  std::printf("late rms error: mrac %.4g, frozen %.4g, pi %.4g rad/s\n", e_a, e_f, e_p);
  EXPECT_LT(e_a, 0.2 * e_f);
  EXPECT_LT(e_a, 0.5 * e_p);
}

}  // namespace
}  // namespace mobman

namespace mobman {
namespace {

const BaseParams& rmp400() {
  static const BaseParams p = [] {
    std::string f = MOBMAN_LWA3_URDF;
    return load_base_params(f.substr(0, f.find_last_of('/') + 1) + "rmp400.toml");
  }();
  return p;
}

// The scenario's split-mu mode (python/mobman/data/traction.toml).
SplitMuOptions split_mu(TractionControlKind kind) {
  SplitMuOptions o;
  o.simulation.duration = 100.0;
  o.simulation.dt = 1e-3;
  o.simulation.substeps = 4;
  o.plant.cog_height = 0.35;
  o.plant.wheel = {0.3, 0.05, 0.015, 1.2, 0.9, 0.6, 0.2, {}};
  o.plant.wheel.tyre.burckhardt = TyreModel::road("dry_asphalt");
  o.plant.road.phase_times = ParameterVector::Zero(1);
  o.plant.road.phase_scales = ParameterVector::Ones(1);
  o.plant.road.left_scale = 0.05 / 1.17;
  o.plant.road.left_time = 50.0;
  o.plant.road.left_x_min = -std::numeric_limits<double>::infinity();
  o.plant.road.left_x_max = std::numeric_limits<double>::infinity();
  o.track = {1.0, 20.0, 1.0, 0.2};
  TractionBaseControlOptions& c = o.controller;
  c.kind = kind;
  c.torque_limit = 119.0;
  c.speed_gain = 0.5;
  c.heading_gain = 2.0;
  c.lateral_gain = 1.0;
  c.slip_limit = 0.1;
  c.cut_rate = 50.0;
  const double j_grip = 0.3 + 25.0 * 0.265 * 0.265;
  c.mrac = {20.0, j_grip, 0.2, 1.5 * j_grip, 0.05, 0.265 * 245.0, 1.5, ParameterVector(4), 0.0, 0.0};
  c.mrac.gamma << 20.0, 20.0, 2.0, 2.0;
  c.pi = {j_grip, 5.0};
  c.body_bandwidth = 10.0;
  return o;
}

// The largest distance of the path from the track's centre line after t0 [m].
double max_lateral_deviation(const sim::RunResult& r, const Track& track, double t0) {
  const auto& t = r.log.channel("t").data;
  const auto& pose = r.log.channel("pose").data;
  double worst = 0.0;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0) {
      const double x = pose[3 * k], y = pose[3 * k + 1];
      const Eigen::Vector3d line = track.line(x);
      worst = std::max(worst, std::abs(y - line(0)) / std::sqrt(1.0 + line(1) * line(1)));
    }
  return worst;
}

TEST(SplitMu, AdaptiveKeepsTheTrackWithoutTractionControlItIsLost) {
  const Track track(split_mu(TractionControlKind::kMrac).track);
  double dev[3];
  const TractionControlKind kinds[3] = {TractionControlKind::kMrac, TractionControlKind::kPi, TractionControlKind::kNone};
  for (int i = 0; i < 3; ++i) {
    const sim::RunResult r = run_split_mu(rmp400(), split_mu(kinds[i]));
    ASSERT_TRUE(r.ok());
    dev[i] = max_lateral_deviation(r, track, 0.0);
    const auto& slip = r.log.channel("slip").data;
    double peak = 0.0;
    for (double s : slip) peak = std::max(peak, std::abs(s));
    std::printf("%s: max lateral deviation %.3f m, peak slip %.3f\n", options::enum_name(kinds[i]), dev[i], peak);
  }
  // The stated bound (docs/traction.md), better than the PI, and the track is lost without traction control.
  EXPECT_LT(dev[0], 0.6);
  EXPECT_LT(dev[0], 0.9 * dev[1]);
  EXPECT_GT(dev[2], 5.0);
  // The baseline is fair: without the friction drop it keeps the track.
  SplitMuOptions dry = split_mu(TractionControlKind::kNone);
  dry.plant.road.left_time = std::numeric_limits<double>::infinity();
  EXPECT_LT(max_lateral_deviation(run_split_mu(rmp400(), dry), track, 0.0), 0.3);
}

}  // namespace
}  // namespace mobman

#include "alloc_counter.hpp"

namespace mobman {
namespace {

// The hot path (docs/design.md): the four-wheel loop runs without allocating.
TEST(SplitMu, LoopDoesNotAllocate) {
  SplitMuOptions o = split_mu(TractionControlKind::kMrac);
  const TractionBasePlant plant(rmp400(), o.plant, o.track);
  TractionBaseController controller(rmp400(), o.controller, o.plant.wheel, 1e-3);
  const Track track(o.track);
  sim::LoopSettings loop;
  loop.dt = 1e-3;
  loop.steps = 2000;
  loop.substeps = 4;
  TractionBasePlant::State x = plant.rolling(0.0, 0.0, 0.0, 1.0);
  test::expect_loop_does_not_allocate(plant, controller, track, x, loop,
                                      [](auto&&...) noexcept {});
  // With each wheel's mu-slip estimator (slip_limit_kind = estimated).
  MuSlipEstimatorOptions& e = o.controller.peak_seeking.emplace();
  e = {0.02, 0.999, 1.0, 10.0, ParameterVector::LinSpaced(8, 20.0, 320.0), ParameterVector(2), 0.05, 0.03, 0.25, 0.6};
  e.prior << 1.2801, 0.52;
  o.controller.slip_limit_kind = SlipLimitKind::kEstimated;
  TractionBaseController estimated(rmp400(), o.controller, o.plant.wheel, 1e-3);
  x = plant.rolling(0.0, 0.0, 0.0, 1.0);
  test::expect_loop_does_not_allocate(plant, estimated, track, x, loop, [](auto&&...) noexcept {});
}

}  // namespace
}  // namespace mobman
