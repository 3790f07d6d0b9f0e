// Adaptive velocity control of the skid-steer base on (3.121) (issue 7, mode
// "consistent"): with the true parameters the eta closed loop is its
// reference model; the estimates converge on the free-body plant and stay in
// their sets; the loop does not allocate.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "mobman/io/number_table.hpp"
#include "mobman/sim/base_mrac_tracking.hpp"

namespace mobman {
namespace {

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
  EXPECT_EQ(sim::run_loop(plant, ctl, NoReference{}, x, loop(2.0), rec).status, sim::LoopStatus::Ok);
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

sim::BaseMracSettings settings(double duration) {
  sim::BaseMracSettings s;
  s.loop = loop(duration);
  return s;
}

TEST(VelocityMrac, ConvergesOnTheFreeBodyPlantAndStaysInItsSet) {
  const BaseParams p = vehicle();
  const BaseTrajectory ref = BaseTrajectory::sine({0, 0}, 0.1, 1.0, 1.0);
  const VelocityMracOptions o = options(175.0, 5.469);
  sim::BaseMracSettings s = settings(40.0);
  s.initial_pose << 0.0, -0.2, 0.0;  // as data/mrac.toml's [consistent]
  const sim::Log log = sim::run_base_mrac(p, p, {2.0, 50.0, 10.0}, o, ref, s);
  const auto& est = log.channel("estimates").data;
  const size_t n = est.size() / 2;
  for (size_t k = 0; k < n; ++k) {
    ASSERT_GE(est[2 * k], 100.0);
    ASSERT_LE(est[2 * k], 250.0);
    ASSERT_GE(est[2 * k + 1], 3.125);
    ASSERT_LE(est[2 * k + 1], 7.813);
  }
  // m to 1 % (excited by the rolling resistance and the accelerations); J
  // only to 10 %: the yaw channel is dominated by the friction moment and the
  // free-body plant's lateral skid is outside the constrained model
  // (docs/mrac.md, measured -6 %).
  EXPECT_NEAR(est[2 * (n - 1)], 150.0, 1.5);
  EXPECT_NEAR(est[2 * (n - 1) + 1], 4.25, 0.425);
}

TEST(VelocityMrac, OnTheConstrainedModelBothEstimatesConverge) {
  // On the model the design assumes (3.121), with the drive, m converges and J
  // creeps towards the truth: the sine excites J only weakly (phi_J ~ omega_dot
  // ~ 0.01 rad/s^2), so a larger gain is needed (docs/mrac.md).
  const BaseParams p = vehicle();
  const BaseTrajectory ref = BaseTrajectory::sine({0, 0}, 0.1, 1.0, 1.0);
  sim::BaseMracSettings s = settings(60.0);
  s.initial_pose << 0.0, -0.2, 0.0;
  s.plant = sim::BasePlantKind::Constrained;
  VelocityMracOptions o = options(175.0, 5.469);
  o.estimator.gamma(1) = 2e4;
  const sim::Log log = sim::run_base_mrac(p, p, {2.0, 50.0, 10.0}, o, ref, s);
  const auto& est = log.channel("estimates").data;
  const size_t n = est.size() / 2;
  EXPECT_NEAR(est[2 * (n - 1)], 150.0, 0.15);
  EXPECT_NEAR(est[2 * (n - 1) + 1], 4.25, 0.15);
  EXPECT_GT(est[2 * (n - 1) + 1], est[2 * (n / 2) + 1]);  // still approaching from below
}

TEST(VelocityMrac, LoopDoesNotAllocate) {
  const BaseParams p = vehicle();
  const BaseTrajectory ref = BaseTrajectory::sine({0, 0}, 0.1, 1.0, 1.0);
  sim::BaseMracController ctl(p, {2.0, 50.0, 10.0}, options(175.0, 5.469), 1e-3);
  const FreeBodyPlant plant(p, p, 1.0);
  FreeBodyPlant::State x = FreeBodyPlant::State::Zero();
  double sink = 0;
  auto rec = [&](int, double, const FreeBodyPlant::State&, const BaseMeasurement& y, const BaseReferenceSample&,
                 const Eigen::Vector2d& u) noexcept { sink += y.pose(0) + u(0) + ctl.mrac().estimates()(0); };
  const std::size_t before = test::allocation_count();
  const sim::LoopResult r = sim::run_loop(plant, ctl, ref, x, loop(2.0), rec);
  EXPECT_EQ(test::allocation_count() - before, 0u);
  EXPECT_EQ(r.status, sim::LoopStatus::Ok);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace mobman
