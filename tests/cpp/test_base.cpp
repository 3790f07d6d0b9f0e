// Skid-steer base: parameters, kinematics, friction, drive, plants,
// trajectories, controllers and the tracking loop (the acceptance of docs/base.md).
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "alloc_counter.hpp"
#include "test_support.hpp"
#include "mobman/io/number_table.hpp"
#include "mobman/experiments/base_tracking.hpp"

namespace mobman {
namespace {

using test::refusal;

// The packaged data file sits next to the packaged URDF.
std::string data_file(const std::string& name) {
  std::string p = MOBMAN_LWA3_URDF;
  return p.substr(0, p.find_last_of('/') + 1) + name;
}

const BaseParams& rmp400() {
  static const BaseParams p = load_base_params(data_file("rmp400.toml"));
  return p;
}

std::string error_of(const std::map<std::string, double>& v) {
  try {
    BaseParams::from_values(v);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

std::map<std::string, double> rmp400_values() { return read_number_table(data_file("rmp400.toml")); }

// ------------------------------------------------------------- parameters
TEST(BaseParams, Rmp400Loads) {
  const BaseParams& p = rmp400();
  EXPECT_DOUBLE_EQ(p.wheel_radius, 0.265);
  EXPECT_DOUBLE_EQ(p.half_track, 0.31);
  EXPECT_DOUBLE_EQ(p.torque_constant, 0.071);
  EXPECT_DOUBLE_EQ(p.gear_ratio, 24.0);
  EXPECT_NEAR(p.peak_wheel_torque(), 0.071 * 24 * 70, 1e-12);
  // (3.94): the four normal loads carry the weight and balance the moments (3.93).
  const Eigen::Vector4d N = wheel_normal_loads(p);
  EXPECT_NEAR(N.sum(), p.mass * p.gravity, 1e-9);
  EXPECT_NEAR(N(0) * p.rear_axle, N(1) * p.front_axle, 1e-9);
}

TEST(BaseParams, BadValuesRefusedWithTheKeyAsTheFileWritesIt) {
  auto v = rmp400_values();
  EXPECT_EQ(error_of(v), "");
  // Each message starts with the key as [table] key of the vehicle file and states the declared range.
  const std::tuple<const char*, double, const char*> bad[] = {
      {"geometry.mass", -1.0, "geometry.mass: must be in [1e-06, 1000000], got -1"},
      {"geometry.mass", 1e300, "geometry.mass: must be in [1e-06, 1000000], got 1e+300"},
      {"geometry.yaw_inertia", 0.0, "geometry.yaw_inertia: must be in [1e-12, 1e+12], got 0"},
      {"geometry.wheel_radius", std::nan(""), "geometry.wheel_radius: must be in (0, 1000], got nan"},
      {"drive.peak_current", std::numeric_limits<double>::infinity(), "drive.peak_current: must be > 0, got inf"},
      {"geometry.rear_axle", -0.1, "geometry.rear_axle: must be in [0, 1000], got -0.1"},
      {"friction.x_icr", 1.0, "friction.x_icr: must be in [-rear_axle, front_axle]"},
      {"drive.continuous_current", 80.0, "drive.continuous_current: must be <= peak_current"},
      {"friction.mu_longitudinal", 0.9, "friction.mu_longitudinal: must be < mu_lateral"},
      {"drive.armature_inductance", 0.0, "drive.armature_inductance: must be > 0, got 0"}};
  for (const auto& [key, value, message] : bad) {
    auto w = v;
    w[key] = value;
    EXPECT_EQ(error_of(w).rfind(message, 0), 0u) << key << ": " << error_of(w);
  }
  auto w = v;
  w["geometry.rear_axle"] = 0.0;
  w["geometry.front_axle"] = 0.0;
  w["friction.x_icr"] = 0.0;
  EXPECT_NE(error_of(w).find("geometry.front_axle: rear_axle + front_axle must be > 0"), std::string::npos);
  w = v;
  w["geometry.wheel_radious"] = 0.3;
  EXPECT_NE(error_of(w).find("geometry.wheel_radious: unknown key"), std::string::npos);
  w = v;
  w["drive.mass"] = v["geometry.mass"];  // a key in another table than its own
  EXPECT_NE(error_of(w).find("drive.mass: unknown key"), std::string::npos);
  w = v;
  w.erase("drive.gear_ratio");
  EXPECT_NE(error_of(w).find("drive.gear_ratio: missing"), std::string::npos);
}

TEST(BaseParams, ALoadedFileNamesItselfInItsErrors) {
  const std::string path = testing::TempDir() + "/bad_vehicle.toml";
  std::ifstream in(data_file("rmp400.toml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("gear_ratio = 24.0"), 17, "gear_ratio = -2.0");
  std::ofstream(path) << text;
  try {
    load_base_params(path);
    ADD_FAILURE() << "a negative gear ratio must be refused";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": drive.gear_ratio: must be > 0, got -2");
  }
}

TEST(DriveStage, ItsPartsCheckTheirParametersAtConstruction) {
  EXPECT_EQ(refusal([] { DriveStage(rmp400(), 2000.0); }), "");
  for (const double w : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(refusal([&] { DriveStage(rmp400(), w); }).rfind("current_bandwidth: must be > 0, got ", 0), 0u) << w;
    EXPECT_EQ(refusal([&] { CurrentController(rmp400(), w); }).rfind("current_bandwidth: must be > 0", 0), 0u) << w;
  }
  BaseParams p = rmp400();
  p.continuous_current = 2 * p.peak_current;  // a negative I^2 t budget
  EXPECT_EQ(refusal([&] { CurrentLimiter{p}; }).rfind("drive.continuous_current: must be <= peak_current", 0), 0u);
  p = rmp400();
  p.armature_inductance = std::nan("");
  EXPECT_EQ(refusal([&] { CurrentController(p, 2000.0); }).rfind("drive.armature_inductance: must be > 0", 0), 0u);
  EXPECT_EQ(refusal([&] { DriveStage(p, 2000.0); }).rfind("drive.armature_inductance: must be > 0", 0), 0u);
}

// ------------------------------------------------------------- kinematics
TEST(SkidSteerKinematics, WheelSpeedsInvertBodyVelocity) {
  const BaseParams& p = rmp400();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 100; ++i) {
    const double v = u(rng), w = u(rng);
    const Eigen::Vector2d ws = wheel_speeds(p, v, w);
    EXPECT_TRUE(body_velocity(p, ws(0), ws(1)).isApprox(Eigen::Vector2d(v, w), 1e-12));
    // The wheels' longitudinal contact speeds are r w_L (wheels 1, 2) and r w_R (3, 4): (3.84)-(3.85).
    const Eigen::Matrix<double, 2, 4> c = wheel_contact_velocities(p, v, -p.x_icr * w, w);
    EXPECT_NEAR(c(0, 0), p.wheel_radius * ws(0), 1e-12);
    EXPECT_NEAR(c(0, 2), p.wheel_radius * ws(1), 1e-12);
    // (3.84) lateral rows: v_F = (b - x_ICR) w, v_B = (-a - x_ICR) w.
    EXPECT_NEAR(c(1, 1), (p.front_axle - p.x_icr) * w, 1e-12);
    EXPECT_NEAR(c(1, 0), (-p.rear_axle - p.x_icr) * w, 1e-12);
  }
}

TEST(SkidSteerKinematics, VelocityMapSpansTheConstraintNullSpace) {
  for (double th : {-2.0, 0.0, 0.7, 3.0})
    for (double x : {-0.2, 0.0, 0.25}) {
      EXPECT_LT((constraint_matrix(th, x) * velocity_map(th, x)).norm(), 1e-15);  // (3.90)
    }
}

TEST(SkidSteerKinematics, TurningModelCorrected) {
  const double d = 0.62;
  // (3.62) corrected: r = (Vo + Vi)/(Vo - Vi) d/2; Vi = -Vo turns on the spot.
  EXPECT_DOUBLE_EQ(turning_radius(1.0, -1.0, d), 0.0);
  EXPECT_TRUE(std::isinf(turning_radius(1.0, 1.0, d)));
  for (double r : {0.1, 0.31, 1.0, 5.0}) {
    const Eigen::Vector2d s = side_speeds_for_turn(r, 0.8, d);
    EXPECT_NEAR(turning_radius(s(0), s(1), d), r, 1e-12);
    EXPECT_NEAR((s(0) + s(1)) / 2, 0.8, 1e-12);  // (3.63)
  }
  // The seed's literal (3.62) would give d/2 for every turn.
  const double literal = (1.0 + 0.5) / (1.0 + 0.5) * d / 2;
  EXPECT_NE(literal, turning_radius(1.0, 0.5, d));
}

TEST(SkidSteerKinematics, IcrOfARigidMotion) {
  // ICR of (v_x, v_y, w) is the body point with zero velocity.
  const BaseParams& p = rmp400();
  const Eigen::Vector2d c = icr(0.4, -0.1, 0.5);
  EXPECT_NEAR(0.4 - 0.5 * c.y(), 0.0, 1e-15);
  EXPECT_NEAR(-0.1 + 0.5 * c.x(), 0.0, 1e-15);
  EXPECT_NEAR(constraint_residual(-0.1, 0.5, c.x()), 0.0, 1e-15);  // (3.87)
  EXPECT_TRUE(std::isnan(icr(1.0, 0.0, 0.0).x()));
  (void)p;
}

// ----------------------------------------------------- reduced dynamics
TEST(ConstrainedDynamics, ProjectionOfTheFreeBodyModel) {
  // (3.122)-(3.125) against the explicit products S^T M S, S^T M S_dot,
  // S^T B, S^T R with R in the world frame (3.105)-(3.108). This checks the
  // projection given the body-frame resistance; ground_resistance itself is
  // checked against a second formulation in test_limits.cpp.
  BaseParams p = rmp400();
  p.rear_axle = 0.2, p.front_axle = 0.4;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 50; ++i) {
    const double th = 3 * u(rng), x = 0.15 * u(rng), xd = u(rng);
    const Eigen::Vector2d eta(u(rng), u(rng));
    const ReducedDynamics d = reduced_dynamics(p, eta, x, xd);
    const Matrix32 S = velocity_map(th, x);
    const double c = std::cos(th), s = std::sin(th), w = eta(1);
    Matrix32 Sd;
    Sd << -s * w, xd * s + x * c * w, c * w, -xd * c + x * s * w, 0, 0;
    const Eigen::Matrix3d M = Eigen::Vector3d(p.mass, p.mass, p.yaw_inertia).asDiagonal();
    Eigen::Matrix<double, 3, 2> B;
    B << c, c, s, s, -p.half_track, p.half_track;
    B /= p.wheel_radius;
    const GroundResistance g = ground_resistance(p, eta(0), -x * w, w);
    const Eigen::Vector3d R(c * g.longitudinal - s * g.lateral, s * g.longitudinal + c * g.lateral, g.moment);
    EXPECT_TRUE(d.M.isApprox(S.transpose() * M * S, 1e-12));
    EXPECT_TRUE(d.C.isApprox(S.transpose() * M * Sd, 1e-12) || (S.transpose() * M * Sd).norm() < 1e-12);
    EXPECT_TRUE(d.B.isApprox(S.transpose() * B, 1e-12));
    EXPECT_LT((d.R - S.transpose() * R).norm(), 1e-9 * (1 + R.norm()));
  }
}

// -------------------------------------------------- free-body plant
using FState = FreeBodyPlant::State;

template <class Plant>
typename Plant::State integrate(const Plant& plant, typename Plant::State x, const Eigen::Vector2d& u, double T,
                                double dt = 1e-3) {
  const auto f = [&](const typename Plant::State& s, double t) { return plant.derivative(s, u, t); };
  for (int k = 0; k < static_cast<int>(std::lround(T / dt)); ++k) x = sim::rk4_step(f, x, k * dt, dt);
  return x;
}

TEST(FreeBodyPlant, StraightDrivingHasNoLateralSlip) {
  for (double rear : {0.29, 0.15}) {  // symmetric and asymmetric loads
    BaseParams p = rmp400();
    p.rear_axle = rear;
    const FreeBodyPlant plant(p);
    const double th0 = 0.4;
    FState x = FreeBodyPlant::state({1.0, 2.0, th0});
    for (int k = 0; k < 5; ++k) {
      x = integrate(plant, x, Eigen::Vector2d(12.0, 12.0), 1.0);
      const BaseMeasurement m = plant.measure(x);
      EXPECT_GT(m.body_velocity(0), 0.1);
      EXPECT_LT(std::abs(m.body_velocity(1)), 1e-12);  // v_y = 0
      EXPECT_LT(std::abs(m.body_velocity(2)), 1e-12);
      const Eigen::Matrix<double, 2, 4> c =
          wheel_contact_velocities(p, m.body_velocity(0), m.body_velocity(1), m.body_velocity(2));
      EXPECT_LT(c.row(1).cwiseAbs().maxCoeff(), 1e-12);  // every wheel's lateral slip
      EXPECT_NEAR(x(2), th0, 1e-12);
      // moving along the heading: the displacement is parallel to (cos th, sin th)
      EXPECT_NEAR(-std::sin(th0) * (x(0) - 1.0) + std::cos(th0) * (x(1) - 2.0), 0.0, 1e-9);
    }
  }
}

TEST(FreeBodyPlant, ZeroRadiusTurnMatchesIcrGeometry) {
  const BaseParams& p = rmp400();
  const FreeBodyPlant plant(p);
  const FState x = integrate(plant, FreeBodyPlant::state({0.5, -0.3, 1.0}), Eigen::Vector2d(-20.0, 20.0), 4.0);
  const BaseMeasurement m = plant.measure(x);
  const double w = m.body_velocity(2);
  ASSERT_GT(w, 0.2);  // turning left on the spot
  // Opposite side speeds: turning radius zero (3.62 corrected) ...
  EXPECT_NEAR(turning_radius(p.wheel_radius * m.wheel_speed(1), p.wheel_radius * m.wheel_speed(0), 2 * p.half_track),
              0.0, 1e-9);
  // ... and the ICR of the simulated motion is at the CoM, (x_ICR, y_ICR) = (x_icr, 0), a = b.
  const Eigen::Vector2d c = icr(m.body_velocity(0), m.body_velocity(1), w);
  EXPECT_NEAR(c.x(), p.x_icr, 1e-6);
  EXPECT_NEAR(c.y(), 0.0, 1e-6);
  EXPECT_NEAR(x(0), 0.5, 1e-6);
  EXPECT_NEAR(x(1), -0.3, 1e-6);
  // With the CoM behind mid-wheelbase (a < b) the rear axle carries more load
  // (3.94) and skids less: the ICR moves towards it, staying in [-a, 0).
  BaseParams q = p;
  q.rear_axle = 0.19, q.front_axle = 0.39;
  const FreeBodyPlant rear_heavy(q);
  const BaseMeasurement mr = rear_heavy.measure(
      integrate(rear_heavy, FreeBodyPlant::state({0, 0, 0}), Eigen::Vector2d(-20.0, 20.0), 4.0));
  const Eigen::Vector2d cr = icr(mr.body_velocity(0), mr.body_velocity(1), mr.body_velocity(2));
  EXPECT_LT(cr.x(), -0.05);
  EXPECT_GT(cr.x(), -q.rear_axle);
}

TEST(FreeBodyPlant, WithoutInputItOnlyLosesEnergy) {
  const BaseParams& p = rmp400();
  const FreeBodyPlant plant(p);
  const ConstrainedPlant constrained(p);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    FState x = FreeBodyPlant::state({u(rng), u(rng), 3 * u(rng)}, {2 * u(rng), 0.5 * u(rng), 2 * u(rng)},
                                    {30 * u(rng), 30 * u(rng)});
    ConstrainedPlant::State xc = ConstrainedPlant::state({0, 0, 0}, {2 * u(rng), 2 * u(rng)}, {30 * u(rng), 30 * u(rng)});
    double E = plant.energy(x), Ec = constrained.energy(xc);
    const double E0 = E;
    for (int k = 0; k < 3000; ++k) {
      x = integrate(plant, x, Eigen::Vector2d::Zero(), 1e-3);
      xc = integrate(constrained, xc, Eigen::Vector2d::Zero(), 1e-3);
      const double En = plant.energy(x), Ecn = constrained.energy(xc);
      ASSERT_LE(En, E + 1e-9 * E0) << "trial " << trial << " step " << k;
      ASSERT_LE(Ecn, Ec + 1e-9 * (1 + Ec)) << "trial " << trial << " step " << k;
      E = En, Ec = Ecn;
    }
    EXPECT_LT(E, 0.2 * E0);  // friction and the armature resistance brake the vehicle
  }
}

TEST(BasePlants, ConstrainedAndFreeBodyAgreeOnSlowManoeuvres) {
  // Same voltages, a slow curve for 20 s.
  const BaseParams& p = rmp400();
  const FreeBodyPlant fb(p);
  const ConstrainedPlant cm(p);
  FState x = FreeBodyPlant::state({0, 0, 0});
  ConstrainedPlant::State y = ConstrainedPlant::state({0, 0, 0});
  double max_dp = 0, max_dth = 0;
  for (int k = 0; k < 200; ++k) {
    const double t = 0.1 * k;
    const Eigen::Vector2d u(1.0 + 2.0 * std::sin(0.5 * t), 12.0 - 1.0 * std::sin(0.3 * t));
    x = integrate(fb, x, u, 0.1);
    y = integrate(cm, y, u, 0.1);
    max_dp = std::max(max_dp, (x.head<2>() - y.head<2>()).norm());
    max_dth = std::max(max_dth, std::abs(x(2) - y(2)));
  }
  const BaseMeasurement m = fb.measure(x);
  EXPECT_GT(m.body_velocity(0), 0.1);
  EXPECT_GT(std::abs(x(2)), 0.5);  // it did turn
  EXPECT_LT(max_dp, 0.02);         // within 2 cm over ~3 m
  EXPECT_LT(max_dth, 0.01);
  std::cout << "    (a) vs (b): max position difference " << max_dp << " m, heading " << max_dth << " rad\n";
}

// ------------------------------------------------------------- drive
TEST(ElectricDrive, CurrentLimitFoldsBackToContinuous) {
  const BaseParams& p = rmp400();
  CurrentLimiter lim(p);
  EXPECT_DOUBLE_EQ(lim.limit()(0), p.peak_current);
  double t = 0;
  while (lim.limit()(0) > p.continuous_current + 1e-9 && t < 100) {
    const Eigen::Vector2d i = lim.limit();
    lim.update(i, 1e-3);
    t += 1e-3;
  }
  EXPECT_GT(t, p.peak_current_time);  // at least t_peak at (decreasing) peak current
  EXPECT_LT(t, 100);
  for (int k = 0; k < 1000; ++k) lim.update(Eigen::Vector2d::Constant(p.continuous_current), 1e-3);
  EXPECT_NEAR(lim.limit()(0), p.continuous_current, 1e-9);  // continuous current is sustainable
  for (int k = 0; k < 100000; ++k) lim.update(Eigen::Vector2d::Zero(), 1e-3);
  EXPECT_DOUBLE_EQ(lim.limit()(0), p.peak_current);  // cools down
}

TEST(ElectricDrive, CurrentLoopReachesItsReference) {
  const BaseParams& p = rmp400();
  CurrentController cc(p, 300.0);
  Eigen::Vector2d i = Eigen::Vector2d::Zero();
  const Eigen::Vector2d w(5.0, -3.0), ref(20.0, -10.0);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d u = cc.step(ref, i, w, 1e-3);
    EXPECT_LE(u.cwiseAbs().maxCoeff(), side_voltage_limit(p));
    const auto f = [&](const Eigen::Vector2d& s, double) -> Eigen::Vector2d { return current_rate(p, u, s, w); };
    i = sim::rk4_step(f, i, 0.0, 1e-3);
  }
  EXPECT_LT((i - ref).norm(), 1e-3);
  EXPECT_TRUE(side_torques(p, i).isApprox(2 * p.gear_ratio * p.torque_constant * i));  // (3.70)
}

// ------------------------------------------------------------- references
TEST(BaseTrajectory, AnalyticDerivativesMatchFiniteDifferences) {
  const std::vector<BaseTrajectory> refs = {
      BaseTrajectory::line({1, 2}, 0.7, 0.5),
      BaseTrajectory::circle({0, 0}, 2.0, 0.4, 0.3, false),
      BaseTrajectory::figure_eight({1, 0}, 2.0, 60.0),
      BaseTrajectory::sine({0, 0}, 0.1, 1.0, 1.0),
      BaseTrajectory::sine({0, 0}, 0.1, 1.0, 1.0).with_x_icr(0.1),
      BaseTrajectory::waypoints({0, 5, 10, 20}, {{0, 0}, {1, 0.5}, {2, 0}, {4, 1}}, {0.2, 0}, {0.2, 0.1}, 0.01)};
  const double h = 1e-5;
  for (size_t n = 0; n < refs.size(); ++n)
    for (double t : {0.3, 2.7, 7.1, 13.4}) {
      const BaseReferenceSample a = refs[n].sample(t - h), b = refs[n].sample(t + h), r = refs[n].sample(t);
      Eigen::Vector3d dq = (b.q - a.q) / (2 * h);
      dq(2) = wrap_angle(b.q(2) - a.q(2)) / (2 * h);
      EXPECT_LT((dq - r.q_dot).norm(), 1e-7) << n << " t=" << t;
      EXPECT_LT(((b.q_dot - a.q_dot) / (2 * h) - r.q_ddot).norm(), 1e-6) << n << " t=" << t;
      EXPECT_LT(((b.eta - a.eta) / (2 * h) - r.eta_dot).norm(), 1e-6) << n << " t=" << t;
      EXPECT_GT(r.eta(0), 0.0);  // v_d > 0
      EXPECT_LT((r.q_dot - velocity_map(r.q(2), n == 4 ? 0.1 : 0.0) * r.eta).norm(), 1e-12);  // (3.126)
    }
}

TEST(BaseTrajectory, WaypointsPassThroughAndBadOnesAreRefused) {
  const BaseTrajectory w =
      BaseTrajectory::waypoints({0, 5, 10}, {{0, 0}, {1, 0.5}, {2, 0}}, {0.2, 0}, {0.2, 0}, 0.01);
  EXPECT_LT((w.path(5.0).col(0) - Eigen::Vector2d(1, 0.5)).norm(), 1e-12);
  EXPECT_LT((w.path(10.0).col(0) - Eigen::Vector2d(2, 0)).norm(), 1e-12);
  EXPECT_LT((w.path(0.0).col(1) - Eigen::Vector2d(0.2, 0)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(w.end_time(), 10.0);
  EXPECT_NE(refusal([] { BaseTrajectory::waypoints({0, 5, 5}, {{0, 0}, {1, 0}, {2, 0}}, {1, 0}, {1, 0}, 0.01); })
                .find("reference.t"),
            std::string::npos);
  EXPECT_NE(refusal([] { BaseTrajectory::waypoints({0, 5}, {{0, 0}, {1, 0}}, {0, 0}, {0.2, 0}, 0.01); })
                .find("speed falls"),
            std::string::npos);
  EXPECT_NE(refusal([] { BaseTrajectory::circle({0, 0}, -1, 1, 0, true); }).find("reference.radius"), std::string::npos);
  EXPECT_NE(refusal([] { BaseTrajectory::line({0, 0}, 0, 0); }).find("reference.speed"), std::string::npos);
  // The table the trajectory came from names its keys (not "reference" whatever it is).
  EXPECT_EQ(refusal([] { BaseTrajectory::line(BaseLineOptions{{0, 0}, 0, 0}, "references.line"); }),
            "references.line.speed: must be > 0, got 0");
  EXPECT_EQ(refusal([] { BaseTrajectory::circle(BaseCircleOptions{{0, std::nan("")}, 1, 1, 0, true}, "c"); }),
            "c.centre: entry 1 must be finite, got nan");
  EXPECT_EQ(refusal([] { BaseTrajectory::figure_eight(BaseFigureEightOptions{{0, 0}, 1, -5}, "r8"); }),
            "r8.period: must be > 0, got -5");
  EXPECT_EQ(refusal([] { BaseTrajectory::sine(BaseSineOptions{{0, 0}, 0.1, 1, INFINITY}, "s"); }),
            "s.wavenumber: must be finite, got inf");
  EXPECT_EQ(refusal([] { BaseTrajectory::waypoints({0, 5, 5}, {{0, 0}, {1, 0}, {2, 0}}, BaseWaypointOptions{{1, 0}, {1, 0}, 0.01}, "w"); }),
            "w.t[2]: must be > t[1] (strictly increasing), got 5");
  EXPECT_EQ(refusal([] { BaseTrajectory::waypoints({0, 5}, {{0, 0}, {1, 0}}, BaseWaypointOptions{{1, 0}, {1, 0}, 0.0}, "w"); }),
            "w.min_speed: must be > 0, got 0");
}

// ------------------------------------------------------------- control
TEST(KinematicTracking, LyapunovFunctionDecreasesForTheKinematicModel) {
  // Kanayama's V = (e_x^2 + e_y^2)/2 + (1 - cos e_th)/k_y is non-increasing
  // when the base follows eta_c exactly (q_dot = S(q) eta_c), v_d > 0.
  const KinematicTrackingGains g{1.5, 8.0, 3.0};
  const double x_icr = 0.05;
  const KinematicTracking law(g, x_icr);
  const BaseTrajectory ref = BaseTrajectory::figure_eight({0, 0}, 2.0, 60.0).with_x_icr(x_icr);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::Vector3d q = ref.sample(0).q + Eigen::Vector3d(0.5 * u(rng), 0.5 * u(rng), 1.5 * u(rng));
    auto V = [&](const Eigen::Vector3d& e) { return 0.5 * e.head<2>().squaredNorm() + (1 - std::cos(e(2))) / g.k_y; };
    double Vk = V(law.error(q, ref.sample(0).q));
    const double V0 = Vk;
    const double dt = 1e-3;
    for (int k = 0; k < 30000; ++k) {
      const double t = k * dt;
      auto f = [&](const Eigen::Vector3d& s, double ts) -> Eigen::Vector3d {
        return velocity_map(s(2), x_icr) * law.command(s, ref.sample(ts));
      };
      q = sim::rk4_step(f, q, t, dt);
      const double Vn = V(law.error(q, ref.sample(t + dt).q));
      ASSERT_LE(Vn, Vk + 1e-12) << "trial " << trial << " step " << k;
      Vk = Vn;
    }
    EXPECT_LT(Vk, 1e-6 * V0 + 1e-12);
  }
}

const KinematicTrackingGains kGains{2.0, 50.0, 10.0};
const VelocityControllerGains kVel{20.0, 100.0, 300.0, true};

BaseTrackingOptions sine_settings(BasePlantKind plant) {
  BaseTrackingOptions s;
  s.simulation.dt = 1e-3;
  s.simulation.duration = 100.0;  // 100 000 steps
  s.plant = plant;
  s.initial_pose << 0.0, -0.2, 0.0;  // 20 cm off and 45 degrees off the sine's start
  s.initial_velocity.setZero();
  s.controller.kinematic = kGains;
  s.controller.velocity = kVel;
  return s;
}

TEST(BaseTracking, SeedSineIsTrackedWithAConvergingError) {
  // Seed Fig 3.24: a sine along x at 0.1 m/s (amplitude 1 m, wavelength 2 pi m: see base_tracking.toml).
  const BaseTrajectory ref = BaseTrajectory::sine({0, 0}, 0.1, 1.0, 1.0);
  for (auto kind : {BasePlantKind::kFreeBody, BasePlantKind::kConstrained})
    for (auto integ : {sim::Integrator::kRk4, sim::Integrator::kSemiImplicitEuler}) {
      BaseTrackingOptions s = sine_settings(kind);
      s.simulation.integrator = integ;
      const sim::RunResult r = run_base_tracking(rmp400(), rmp400(), ref, s);
      ASSERT_EQ(r.status, sim::LoopStatus::kOk);
      ASSERT_EQ(r.steps_done, 100000);
      const std::vector<double>& e = r.log.channel("tracking_error").data;
      auto max_pos = [&](int k0, int k1) {
        double m = 0;
        for (int k = k0; k < k1; ++k) m = std::max(m, std::hypot(e[3 * k], e[3 * k + 1]));
        return m;
      };
      const double e0 = max_pos(0, 1), e_10_20 = max_pos(10000, 20000), late = max_pos(50000, 100000);
      EXPECT_NEAR(e0, 0.2, 1e-12);
      EXPECT_LT(e_10_20, 0.2 * e0);  // converges ...
      EXPECT_LT(late, 5e-3);        // ... to millimetres
      std::cout << "    sine: plant " << int(kind) << " integrator " << int(integ) << ": max |e| 10-20 s " << e_10_20
                << " m, 50-100 s " << late << " m\n";
    }
}

TEST(BaseTracking, TheLoopDoesNotAllocate) {
  const BaseParams& p = rmp400();
  const BaseTrajectory ref = BaseTrajectory::figure_eight({0, 0}, 2.0, 60.0);
  const BaseTrackingOptions s = sine_settings(BasePlantKind::kFreeBody);
  sim::LoopSettings loop = s.simulation.loop();
  loop.steps = 5000;
  PiBaseTracking ctl(p, kGains, kVel, loop.dt);
  const FreeBodyPlant plant(p);
  sim::Log log(loop.steps);
  sim::Recorder<FreeBodyPlant, PiBaseTracking, BaseTrajectory> rec(log, plant, ctl, ref);
  FreeBodyPlant::State x = FreeBodyPlant::state({0.1, -0.1, 0.2});
  for (auto integ : {sim::Integrator::kRk4, sim::Integrator::kSemiImplicitEuler}) {
    loop.integrator = integ;
    const std::size_t before = test::allocation_count();
    const sim::LoopResult res = sim::run_loop(plant, ctl, ref, x, loop, rec);
    const std::size_t after = test::allocation_count();
    EXPECT_EQ(res.steps_done, loop.steps);
    EXPECT_EQ(after - before, 0u);
  }
  // the counter does count
  const std::size_t before = test::allocation_count();
  std::vector<double>* v = new std::vector<double>(10);
  EXPECT_GE(test::allocation_count() - before, 2u);
  delete v;
}

TEST(BaseTracking, BadSettingsRefused) {
  const BaseTrajectory ref = BaseTrajectory::line({0, 0}, 0, 0.5);
  BaseTrackingOptions s = sine_settings(BasePlantKind::kFreeBody);
  auto msg = [&](BaseTrackingOptions st, KinematicTrackingGains kg, VelocityControllerGains vg) {
    st.controller.kinematic = kg;
    st.controller.velocity = vg;
    try {
      run_base_tracking(rmp400(), rmp400(), ref, st);
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // The simulation's keys sit at the top of the configuration (base_tracking.toml): "dt", "substeps".
  BaseTrackingOptions bad = s;
  bad.simulation.dt = -1;
  EXPECT_EQ(msg(bad, kGains, kVel).rfind("dt: must be > 0", 0), 0u) << msg(bad, kGains, kVel);
  bad = s;
  bad.simulation.substeps = 0;
  EXPECT_EQ(msg(bad, kGains, kVel).rfind("substeps: must be", 0), 0u) << msg(bad, kGains, kVel);
  KinematicTrackingGains kg = kGains;
  kg.k_y = -1;
  EXPECT_NE(msg(s, kg, kVel).find("controller.k_y"), std::string::npos);
  VelocityControllerGains vg = kVel;
  vg.bandwidth = 900;  // above 0.5/dt
  EXPECT_NE(msg(s, kGains, vg).find("controller.velocity_bandwidth"), std::string::npos);
  // The rate rule is the options' own: checked by validate under any table, naming that table.
  BaseTrackingOptions fast = s;
  fast.controller.velocity = vg;
  try {
    validate(fast, "run");
    ADD_FAILURE() << "a velocity bandwidth above 0.5/dt must be refused by validate()";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("run.controller.velocity_bandwidth: must be < 0.5/dt = 500, got 900", 0), 0u)
        << e.what();
  }
  const BaseTrajectory short_ref =
      BaseTrajectory::waypoints({0, 5}, {{0, 0}, {1, 0}}, {0.2, 0}, {0.2, 0}, 0.01);
  try {
    run_base_tracking(rmp400(), rmp400(), short_ref, s);
    ADD_FAILURE() << "a simulation longer than its reference must be refused";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("duration: the reference ends"), std::string::npos);
  }
}

TEST(NumberTable, RefusesMalformedFiles) {
  const std::string path = testing::TempDir() + "/bad_base.toml";
  auto write = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      read_number_table(path);
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(write("[geometry]\nmass = heavy\n").find(":2: key 'geometry.mass' must be a finite number"), std::string::npos);
  EXPECT_NE(write("mass = 1\nmass = 2\n").find("'mass' given twice"), std::string::npos);
  EXPECT_NE(write("mass 1\n").find(":1: expected"), std::string::npos);
  EXPECT_EQ(write("# c\n[a]\nmass = 1.5 # kg\n"), "");
  EXPECT_EQ(write("[a]\nmass = 1\n[b]\nmass = 2\n"), "");  // keys are read with their tables: a.mass, b.mass
}

}  // namespace
}  // namespace mobman
