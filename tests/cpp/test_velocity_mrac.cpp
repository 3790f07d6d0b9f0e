// Adaptive velocity control of the skid-steer base on (3.121) (the MRAC
// scenario's design "consistent"): with the true parameters the eta closed loop is its
// reference model; the estimates converge on the free-body plant and stay in
// their sets; the loop does not allocate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "alloc_counter.hpp"
#include "test_support.hpp"
#include "mobman/io/number_table.hpp"
#include "mobman/experiments/base_mrac.hpp"

namespace mobman {
namespace {

using test::refusal;

std::string data_file(const std::string& name) {
  std::string p = MOBMAN_LWA3_URDF;
  return p.substr(0, p.find_last_of('/') + 1) + name;
}

// The RMP400 with the seed's m = 150 kg, I = 4.25 kg m^2 (as mode "consistent").
BaseParams vehicle() {
  BaseParams p = load_base_params(data_file("rmp400.toml"));
  p.mass = 150.0;
  p.yaw_inertia = 4.25;
  return p;
}

VelocityMracOptions options(double m0, double J0) {
  VelocityMracOptions o;
  o.settling_time_v = 0.4;
  o.settling_time_w = 0.4;
  o.filter_pole = 1.0;
  o.current_bandwidth = 300.0;
  o.estimator.gamma = ParameterVector::Constant(2, 1.0);
  o.estimator.gamma << 20.0, 50.0;  // data/mrac.toml
  o.estimator.alpha = 1.0;
  o.estimator.sigma = 0.0;
  o.estimator.dead_zone = 0.0;
  o.estimator.initial = ParameterVector::Constant(2, 0.0);
  o.estimator.initial << m0, J0;
  o.estimator.lower = ParameterVector::Constant(2, 0.0);
  o.estimator.lower << 100.0, 3.125;
  o.estimator.upper = ParameterVector::Constant(2, 0.0);
  o.estimator.upper << 250.0, 7.813;
  return o;
}

// The constrained model (3.121) driven by side torques directly (ideal drive):
// the plant the matching is derived for.
class TorquePlant {
 public:
  using State = Eigen::Matrix<double, 5, 1>;
  using Input = Eigen::Vector2d;
  using Measurement = BaseMeasurement;
  static constexpr int kPositions = 3;
  explicit TorquePlant(const BaseParams& p) : p_(p) {}
  Measurement measure(const State& x) const noexcept {
    Measurement m;
    m.pose = x.head<3>();
    m.body_velocity << x(3), -p_.x_icr * x(4), x(4);
    return m;
  }
  State derivative(const State& x, const Input& tau, double) const noexcept {
    State d;
    d.head<3>() = velocity_map(x(2), p_.x_icr) * x.tail<2>();
    d.tail<2>() = reduced_acceleration(p_, x.tail<2>(), tau, p_.x_icr);
    return d;
  }

 private:
  BaseParams p_;
};

struct TorqueStep {
  VelocityMrac& mrac;
  Eigen::Vector2d eta_c;
  Eigen::Vector2d step(const BaseMeasurement& y, const BaseReferenceSample&, double) noexcept {
    return mrac.torque_command(y, eta_c, Eigen::Vector2d::Zero());
  }
};

struct NoReference {
  BaseReferenceSample sample(double) const noexcept { return {}; }
};

sim::LoopSettings loop(double duration) {
  sim::LoopSettings s;
  s.dt = 1e-3;
  s.steps = static_cast<int>(std::lround(duration / s.dt));
  return s;
}

// Worst |eta(t_k) - eta_m(t_k)| over a step from eta0 to eta_c, with frozen
// estimates theta, and the worst distance to the analytic response
// eta_c + (eta0 - eta_c) exp(-a t).
std::pair<double, double> step_error(const BaseParams& p, const Eigen::Vector2d& theta, const Eigen::Vector2d& eta0,
                                     const Eigen::Vector2d& eta_c) {
  VelocityMrac mrac(p, options(theta(0), theta(1)), 1e-3);
  mrac.set_frozen(true);
  mrac.reset_model(eta0);
  const TorquePlant plant(p);
  TorqueStep ctl{mrac, eta_c};
  TorquePlant::State x;
  x << 0, 0, 0, eta0;
  double model = 0, analytic = 0;
  const Eigen::Vector2d a = mrac.poles();
  auto rec = [&](int, double t, const TorquePlant::State& xs, const BaseMeasurement&, const BaseReferenceSample&,
                 const Eigen::Vector2d&) noexcept {
    const Eigen::Vector2d eta = xs.tail<2>();
    model = std::max(model, (eta - mrac.model_velocity()).cwiseAbs().maxCoeff());
    const Eigen::Vector2d exact = eta_c + (eta0 - eta_c).cwiseProduct((-a * t).array().exp().matrix());
    analytic = std::max(analytic, (eta - exact).cwiseAbs().maxCoeff());
  };
  EXPECT_EQ(sim::run_loop(plant, ctl, NoReference{}, x, loop(2.0), rec).status, sim::LoopStatus::kOk);
  return {model, analytic};
}

TEST(VelocityMrac, PolesFromTheSettlingTimes) {
  const VelocityMrac mrac(vehicle(), options(150, 4.25), 1e-3);
  EXPECT_NEAR(std::exp(-mrac.poles()(0) * 0.4), 0.02, 1e-12);
  EXPECT_NEAR(std::exp(-mrac.poles()(1) * 0.4), 0.02, 1e-12);
}

TEST(VelocityMrac, TrueParametersGiveTheReferenceModelOnTheConstrainedPlant) {
  const BaseParams p = vehicle();
  // Away from the friction's steep region near zero speed the resistance is
  // nearly constant over a period: the sampled loop is the reference model.
  const auto [model, analytic] = step_error(p, {p.mass, p.yaw_inertia + p.mass * p.x_icr * p.x_icr}, {0.5, 0.3},
                                            {1.0, 0.6});
  EXPECT_LT(model, 1e-6);
  EXPECT_LT(analytic, 1e-6);
  // With x_ICR != 0 (Coriolis terms of 3.122) and a fast turn.
  BaseParams q = p;
  q.x_icr = 0.1;
  const auto [m1, a1] = step_error(q, {q.mass, q.yaw_inertia + q.mass * 0.01}, {1.0, 1.0}, {1.5, 2.0});
  EXPECT_LT(m1, 1e-6);
  EXPECT_LT(a1, 1e-6);
}

TEST(VelocityMrac, WrongFrozenEstimatesDepartFromTheModel) {
  const BaseParams p = vehicle();
  const auto [model, analytic] = step_error(p, {200.0, 6.0}, {0.5, 0.3}, {1.0, 0.6});
  EXPECT_GT(model, 1e-3);
  EXPECT_GT(analytic, 1e-3);
}

TEST(VelocityMrac, BadOptionsRefused) {
  VelocityMracOptions o = options(150, 4.25);
  o.settling_time_v = -1;
  EXPECT_THROW(VelocityMrac(vehicle(), o, 1e-3), ModelError);
  o = options(150, 4.25);
  o.settling_time_w = 1e-3;  // pole beyond the sampling rate
  EXPECT_THROW(VelocityMrac(vehicle(), o, 1e-3), ModelError);
  o = options(150, 4.25);
  o.estimator.gamma = ParameterVector::Constant(1, 1.0);
  EXPECT_THROW(VelocityMrac(vehicle(), o, 1e-3), ModelError);
  o = options(300, 4.25);  // initial outside the prior
  EXPECT_THROW(VelocityMrac(vehicle(), o, 1e-3), ModelError);
}

TEST(VelocityMrac, RateChecksNameTheKeysWhereTheValuesLive) {
  const VelocityMracOptions o = options(150, 4.25);
  EXPECT_EQ(refusal([&] { o.check_rate(-1e-3, "consistent.controller", "consistent.dt"); }),
            "consistent.dt: must be > 0, got -0.001");
  EXPECT_EQ(refusal([&] { VelocityMrac(vehicle(), o, 0.0); }), "dt: must be > 0, got 0");
  VelocityMracOptions fast = o;
  fast.settling_time_w = 1e-3;
  EXPECT_EQ(refusal([&] { fast.check_rate(1e-3, "consistent.controller", "consistent.dt"); })
                .rfind("consistent.controller.settling_time_w: must be > ", 0),
            0u);
  fast = o;
  fast.current_bandwidth = -1;  // refused by its declaration, before the drive stage is built
  EXPECT_EQ(refusal([&] { VelocityMrac(vehicle(), fast, 1e-3); }).rfind("controller.current_bandwidth: must be > 0", 0),
            0u);
  BaseParams bad = vehicle();
  bad.gear_ratio = 0;
  EXPECT_EQ(refusal([&] { VelocityMrac(bad, o, 1e-3); }).rfind("drive.gear_ratio: must be > 0", 0), 0u);
}

// The experiment at dt = 1 ms on the free-body plant from rest at the origin,
// Kanayama's gains of data/mrac.toml, no payload.
BaseMracOptions settings(double duration, const VelocityMracOptions& controller) {
  BaseMracOptions s;
  s.duration = duration;
  s.dt = 1e-3;
  s.plant = BasePlantKind::kFreeBody;
  s.initial_pose.setZero();
  s.initial_velocity.setZero();
  s.kinematic = {2.0, 50.0, 10.0};
  s.controller = controller;
  return s;
}

// The log of a run that must not diverge.
sim::Log run_ok(const BaseParams& plant, const BaseParams& model, const BaseTrajectory& ref, const BaseMracOptions& s) {
  sim::RunResult res = run_base_mrac(plant, model, ref, s);
  EXPECT_TRUE(res.ok()) << "the state became non-finite at step " << res.steps_done;
  EXPECT_EQ(res.steps_done, static_cast<int>(std::lround(s.duration / s.dt)));
  return std::move(res.log);
}

TEST(VelocityMrac, ConvergesOnTheFreeBodyPlantAndStaysInItsSet) {
  const BaseParams p = vehicle();
  const BaseTrajectory ref = BaseTrajectory::sine({0, 0}, 0.1, 1.0, 1.0);
  const VelocityMracOptions o = options(175.0, 5.469);
  BaseMracOptions s = settings(40.0, o);
  s.initial_pose << 0.0, -0.2, 0.0;  // as data/mrac.toml's [consistent]
  const sim::Log log = run_ok(p, p, ref, s);
  const auto& est = log.channel("estimates").data;
  const size_t n = est.size() / 2;
  for (size_t k = 0; k < n; ++k) {
    ASSERT_GE(est[2 * k], 100.0);
    ASSERT_LE(est[2 * k], 250.0);
    ASSERT_GE(est[2 * k + 1], 3.125);
    ASSERT_LE(est[2 * k + 1], 7.813);
  }
  // m to 1 % (excited by the rolling resistance and the accelerations). The
  // seed's sine hardly excites J after the start-up (omega_dot <= 0.01 rad/s^2,
  // adaptation time constant ~900 s, docs/mrac.md): J_hat stays where the
  // start-up left it, it moves by less than 0.5 % over the last 20 s.
  EXPECT_NEAR(est[2 * (n - 1)], 150.0, 1.5);
  EXPECT_NEAR(est[2 * (n - 1) + 1], est[2 * (n / 2) + 1], 0.005 * 4.25);
}

// The parametric model is exact on the free-body plant at the measured
// lateral velocity: for random states and torques, with x_ICR != 0 (the
// delta_dot term), diag(m, J) eta_dot + m kappa - [0, m x_ICR delta_dot] = Bbar tau,
// eta_dot from the independent free-body dynamics (3.117).
TEST(VelocityMrac, MassTermsAtTheMeasuredLateralVelocityAreExactOnTheFreeBodyPlant) {
  BaseParams p = vehicle();
  p.rear_axle = 0.25;  // asymmetric loads (3.94)
  for (double x0 : {0.0, 0.1}) {
    BaseParams model = p;
    model.x_icr = x0;
    const VelocityMrac mrac(model, options(150, 4.25), 1e-3);
    const FreeBodyPlant plant(p);
    std::srand(7);
    auto rnd = [] { return 2.0 * std::rand() / RAND_MAX - 1.0; };
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::Vector3d pose(rnd(), rnd(), 3 * rnd()), bv(rnd(), 0.3 * rnd(), 2 * rnd());
      const FreeBodyPlant::State x = FreeBodyPlant::state(pose, bv);
      const Eigen::Vector2d tau(100 * rnd(), 100 * rnd());
      const Eigen::Vector3d qdd = plant.acceleration(x, tau);
      const double c = std::cos(pose(2)), s = std::sin(pose(2));
      // body-frame rates of v_x, v_y (rotating frame)
      const double vx_dot = c * qdd(0) + s * qdd(1) + bv(2) * bv(1), vy_dot = -s * qdd(0) + c * qdd(1) - bv(2) * bv(0);
      const double w_dot = qdd(2), delta_dot = vy_dot + x0 * w_dot;
      const Eigen::Vector2d kappa = mrac.mass_terms({bv(0), bv(2)}, bv(1));
      const Eigen::Vector2d lhs(p.mass * vx_dot + p.mass * kappa(0),
                                (p.yaw_inertia + p.mass * x0 * x0) * w_dot + p.mass * kappa(1) - p.mass * x0 * delta_dot);
      const Eigen::Vector2d rhs = reduced_dynamics(model, Eigen::Vector2d::Zero(), x0).B * tau;
      EXPECT_NEAR(lhs(0), rhs(0), 1e-9 * (1 + rhs.norm()));
      EXPECT_NEAR(lhs(1), rhs(1), 1e-9 * (1 + rhs.norm()));
      // At the constraint's v_y = -x_ICR omega: the constrained model's Rbar + Cbar eta (3.121).
      const ReducedDynamics d = reduced_dynamics(model, {bv(0), bv(2)}, x0);
      const Eigen::Vector2d k0 = mrac.mass_terms({bv(0), bv(2)}, -x0 * bv(2));
      EXPECT_NEAR((k0 * p.mass - d.R - d.C * Eigen::Vector2d(bv(0), bv(2))).norm(), 0.0, 1e-9);
    }
  }
}

// The identification path of modes consistent-slalom (data/mrac.toml): a sine
// with +-45 deg heading swings at 0.2 m/s.
BaseTrajectory slalom() { return BaseTrajectory::sine({0, 0}, 0.2, 0.5, 2.0); }

VelocityMracOptions slalom_options(bool measured) {
  VelocityMracOptions o = options(175.0, 5.469);
  o.estimator.gamma(1) = 1000.0;
  o.measured_lateral_velocity = measured;
  return o;
}

// J_hat / J - 1 at the end, J = I + m x_ICR^2 of the plant at t (x_ICR of the model).
double final_J_error(const sim::Log& log, double x_icr) {
  const auto& est = log.channel("estimates").data;
  const auto& mass = log.channel("mass").data;
  const auto& inertia = log.channel("yaw_inertia").data;
  const size_t n = est.size() / 2;
  const double J = inertia[n - 1] + mass[n - 1] * x_icr * x_icr;
  return est[2 * (n - 1) + 1] / J - 1.0;
}

TEST(VelocityMrac, SlalomIdentifiesJOnTheFreeBodyPlant) {
  // Persistent yaw excitation and the resistance at the measured v_y: J_hat
  // within 2 % in 20 s (measured -0.6 %: the 1 kHz sampling of the stiff
  // friction, see the next test). With the constrained model's v_y = -x_ICR
  // omega the skid's moment error (comparable to J omega_dot) drives J_hat
  // to its bound.
  const BaseParams p = vehicle();
  BaseMracOptions s = settings(20.0, slalom_options(true));
  s.initial_pose << 0.0, -0.2, 0.0;
  EXPECT_LT(std::abs(final_J_error(run_ok(p, p, slalom(), s), p.x_icr)), 0.02);
  s.controller = slalom_options(false);
  EXPECT_GT(std::abs(final_J_error(run_ok(p, p, slalom(), s), p.x_icr)), 0.10);
  // The payload (150 -> 190 kg at 10 s, the inertia with it): J_hat re-converges within 15 s.
  s = settings(25.0, slalom_options(true));
  s.initial_pose << 0.0, -0.2, 0.0;
  s.payload = Payload{10.0, 190.0, 5.383};
  EXPECT_LT(std::abs(final_J_error(run_ok(p, p, slalom(), s), p.x_icr)), 0.02);
  s.controller = slalom_options(false);
  EXPECT_GT(std::abs(final_J_error(run_ok(p, p, slalom(), s), p.x_icr)), 0.05);
}

TEST(VelocityMrac, UnbiasedOnPersistentlyExcitingDataOnTheConstrainedPlant) {
  // On the model the design assumes (noise-free, no skid) the slalom's
  // excitation identifies J; what remains is the discretisation of the
  // parametric model at the loop period (J omega_dot is ~1e-3 of the friction
  // moment), which falls with dt^2: the estimator itself is unbiased.
  const BaseParams p = vehicle();
  double err[2];
  for (int i = 0; i < 2; ++i) {
    BaseMracOptions s = settings(20.0, slalom_options(true));
    s.dt = i == 0 ? 1e-3 : 5e-4;  // round(20 s / dt) periods
    s.initial_pose << 0.0, -0.2, 0.0;
    s.plant = BasePlantKind::kConstrained;
    const sim::Log log = run_ok(p, p, slalom(), s);
    err[i] = std::abs(final_J_error(log, p.x_icr));
    const auto& est = log.channel("estimates").data;
    EXPECT_NEAR(est[est.size() - 2], 150.0, 0.15);
  }
  EXPECT_LT(err[0], 0.015);   // measured 0.78 %
  EXPECT_LT(err[1], 0.005);   // measured 0.19 %
  EXPECT_LT(err[1], err[0] / 2);
}

TEST(VelocityMrac, OnTheConstrainedModelBothEstimatesConverge) {
  // On the model the design assumes (3.121), with the drive, m converges and J
  // creeps towards the truth: the sine excites J only weakly (phi_J ~ omega_dot
  // ~ 0.01 rad/s^2), so a larger gain is needed (docs/mrac.md).
  const BaseParams p = vehicle();
  const BaseTrajectory ref = BaseTrajectory::sine({0, 0}, 0.1, 1.0, 1.0);
  VelocityMracOptions o = options(175.0, 5.469);
  o.estimator.gamma(1) = 2e4;
  BaseMracOptions s = settings(60.0, o);
  s.initial_pose << 0.0, -0.2, 0.0;
  s.plant = BasePlantKind::kConstrained;
  const sim::Log log = run_ok(p, p, ref, s);
  const auto& est = log.channel("estimates").data;
  const size_t n = est.size() / 2;
  EXPECT_NEAR(est[2 * (n - 1)], 150.0, 0.15);
  EXPECT_NEAR(est[2 * (n - 1) + 1], 4.25, 0.15);
  EXPECT_GT(est[2 * (n - 1) + 1], est[2 * (n / 2) + 1]);  // still approaching from below
}

TEST(VelocityMrac, AKnownForceEntersTheModelAndLeavesTheLaw) {
  // The law subtracts the known generalised force d: tau(d) - tau(0) = -Bbar^-1 d (3.125), and the
  // parametric model's z adds it.
  const BaseParams p = vehicle();
  BaseMeasurement y;
  y.body_velocity << 0.3, 0.0, 0.2;
  y.current << 5.0, 7.0;
  const Eigen::Vector2d eta_c(0.4, 0.1), d(30.0, -4.0);
  VelocityMrac plain(p, options(175.0, 5.469), 1e-3), known(p, options(175.0, 5.469), 1e-3);
  known.set_known_force(d);
  plain.set_frozen(true);  // the same estimates in both (the model's z differs: below)
  known.set_frozen(true);
  const Eigen::Vector2d delta = known.torque_command(y, eta_c, Eigen::Vector2d::Zero()) -
                                plain.torque_command(y, eta_c, Eigen::Vector2d::Zero());
  const Eigen::Matrix2d B = reduced_dynamics(p, Eigen::Vector2d::Zero(), p.x_icr).B;
  EXPECT_LT((B * delta + d).norm(), 1e-9 * d.norm());
  // One step after the first sample the filtered z differs by the filtered d, which is not zero.
  EXPECT_GT((known.z() - plain.z()).norm(), 0.0);
}

TEST(VelocityMrac, LoadSharesChangeTheResistanceAsTheWheelsCarry) {
  // All the weight on the front wheels: rho is the front contacts' resistance alone, by hand
  // from (3.98)-(3.99) and (3.107) at a pure forward speed (no lateral or yaw motion).
  const BaseParams p = vehicle();
  VelocityMrac mrac(p, options(175.0, 5.469), 1e-3);
  const Eigen::Vector2d eta(0.5, 0.0);
  const Eigen::Vector2d symmetric = mrac.mass_terms(eta, 0.0);
  mrac.set_load_share(Eigen::Vector4d(0.0, 0.5, 0.5, 0.0));
  const Eigen::Vector2d front = mrac.mass_terms(eta, 0.0);
  const double f = p.mu_longitudinal * smooth_sign(0.5, p.smooth_sign_gain) * p.gravity;  // per kg, both sides
  EXPECT_NEAR(front(0), f, 1e-12);
  EXPECT_NEAR(symmetric(0), f, 1e-12);  // the forward resistance does not depend on where the weight is
  EXPECT_NEAR(front(1), 0.0, 1e-12);    // the sides' moments cancel at omega = 0
  // Turning while skidding sideways (v_y = 0.1 m/s, omega = 0.4 rad/s), the front contacts slide
  // sideways at 0.1 + 0.29 * 0.4 m/s and the rear ones at 0.1 - 0.29 * 0.4: the moment depends on
  // which wheels carry the weight.
  const Eigen::Vector2d turn(0.0, 0.4);
  VelocityMrac even(p, options(175.0, 5.469), 1e-3);
  EXPECT_GT(std::abs(mrac.mass_terms(turn, 0.1)(1) - even.mass_terms(turn, 0.1)(1)), 0.1);
}

TEST(VelocityMrac, LoopDoesNotAllocate) {
  const BaseParams p = vehicle();
  const BaseTrajectory ref = BaseTrajectory::sine({0, 0}, 0.1, 1.0, 1.0);
  MracBaseTracking ctl(p, {2.0, 50.0, 10.0}, options(175.0, 5.469), 1e-3);
  const FreeBodyPlant plant(p, Payload{1.0, p.mass, p.yaw_inertia});
  FreeBodyPlant::State x = FreeBodyPlant::State::Zero();
  double sink = 0;
  auto rec = [&](int, double, const FreeBodyPlant::State&, const BaseMeasurement& y, const BaseReferenceSample&,
                 const Eigen::Vector2d& u) noexcept { sink += y.pose(0) + u(0) + ctl.velocity().estimates()(0); };
  test::expect_loop_does_not_allocate(plant, ctl, ref, x, loop(2.0), rec);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace mobman
