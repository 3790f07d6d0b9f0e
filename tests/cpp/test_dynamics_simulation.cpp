// Simulated arm: a passive arm conserves energy (RK4 at 1 kHz for 10 s),
// friction dissipates it, and the friction model's closed form.
#include <gtest/gtest.h>

#include "mobman/dynamics/energy.hpp"
#include "mobman/dynamics/forward_dynamics.hpp"
#include "mobman/dynamics/friction.hpp"
#include "mobman/sim/integrators.hpp"
#include "test_support.hpp"

namespace mobman {
namespace {

using State = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2 * kMaxDof, 1>;

double total_energy(const ArmModel& m, const State& x) {  // fixed base, standard gravity
  const int n = m.dof();
  return kinetic_energy(m, x.head(n), x.tail(n)) + potential_energy(m, x.head(n));
}

// dx/dt of the arm under tau = -F(qd) (friction on) or tau = 0.
auto arm_ode(const ArmModel& m, bool with_friction) {
  return [&m, with_friction](const State& x, double) noexcept {
    const int n = m.dof();
    VectorJ tau = VectorJ::Zero(n), qdd;
    if (with_friction) {
      friction(m, x.tail(n), tau, FrictionModel::kSmooth);
      tau = -tau;
    }
    forward_dynamics(m, x.head(n), x.tail(n), tau, qdd);
    State dx(2 * n);
    dx << x.tail(n), qdd;
    return dx;
  };
}

// Largest |E(t) - E(0)| / |E(0)| over 10 s of the passive arm (tau = 0).
double energy_drift(const ArmModel& m, State x, double dt, const Environment& env) {
  const int n = m.dof();
  const auto f = [&](const State& s, double) noexcept {
    VectorJ qdd;
    forward_dynamics(m, s.head(n), s.tail(n), VectorJ::Zero(n), qdd, env);
    State dx(2 * n);
    dx << s.tail(n), qdd;
    return dx;
  };
  const auto E = [&](const State& s) {
    return kinetic_energy(m, s.head(n), s.tail(n)) + potential_energy(m, s.head(n), env.gravity);
  };
  const double E0 = E(x);
  double worst = 0.0;
  const int steps = static_cast<int>(std::lround(10.0 / dt));
  for (int k = 0; k < steps; ++k) {
    x = sim::rk4_step(f, x, k * dt, dt);
    worst = std::max(worst, std::abs(E(x) - E0));
  }
  return worst / std::abs(E0);
}

TEST(DynamicsSimulation, PassiveArmConservesEnergyFor10sAt1kHz) {
  // Without gravity, joint rates 2 rad/s (4x the LWA3's speed limits): the
  // kinetic energy is conserved to ~3e-9 at 1 kHz.
  State x(14);
  x << 0.3, 0.8, -0.5, 1.2, 0.4, -0.9, 0.2, 2, -2, 2, 2, -2, 2, 2;
  Environment space;
  space.gravity.setZero();
  EXPECT_LT(energy_drift(test::lwa3(), x, 1e-3, space), 1e-6);
}

TEST(DynamicsSimulation, PassiveArmUnderGravityConservesEnergyToRk4Accuracy) {
  // Released at rest under gravity the arm falls and its light wrist whirls
  // at up to ~150 rad/s: at 1 kHz RK4's truncation error is then ~3e-6 of
  // the energy, at 2 kHz ~1e-7. The drift must shrink at RK4's order (16x
  // for dt/2, > 8 allowed for the chaotic trajectory): it is the integrator's,
  // not the dynamics'.
  State x(14);
  x << 0.3, 0.8, -0.5, 1.2, 0.4, -0.9, 0.2, 0, 0, 0, 0, 0, 0, 0;
  const double coarse = energy_drift(test::lwa3(), x, 1e-3, Environment{});
  const double fine = energy_drift(test::lwa3(), x, 5e-4, Environment{});
  EXPECT_LT(fine, 1e-6);
  EXPECT_GT(coarse / fine, 8.0) << coarse << " " << fine;
}

TEST(DynamicsSimulation, FrictionDissipates) {
  std::vector<Joint> joints = test::lwa3().joints();
  for (Joint& j : joints) {
    j.friction.viscous = 0.5;
    j.friction.coulomb = 0.2;
    j.friction.static_friction = 0.3;
    j.friction.stribeck_velocity = 0.01;
    j.friction.smoothing_velocity = 0.01;
  }
  const ArmModel& l = test::lwa3();
  const ArmModel m(l.name(), l.base_link(), l.tip_link(), joints, l.tip_placement());
  State x(14);
  x << 0.3, 0.8, -0.5, 1.2, 0.4, -0.9, 0.2, 0.5, -0.3, 0.4, 0.2, -0.6, 0.5, 0.8;
  const auto f = arm_ode(m, true);
  double E = total_energy(m, x);
  const double E0 = E;
  for (int k = 0; k < 2000; ++k) {
    x = sim::rk4_step(f, x, k * 1e-3, 1e-3);
    const double En = total_energy(m, x);
    EXPECT_LE(En, E + 1e-9);  // power of friction: -qd . F(qd) <= 0
    E = En;
  }
  EXPECT_LT(E, E0 - 1e-3);
}

TEST(Friction, SeedModelClosedForm) {
  std::vector<Joint> joints = test::lwa3().joints();
  JointFriction p;
  p.viscous = 0.7;
  p.coulomb = 1.5;
  p.static_friction = 2.0;
  p.stribeck_velocity = 0.05;
  p.smoothing_velocity = 1e-3;
  for (Joint& j : joints) j.friction = p;
  const ArmModel& l = test::lwa3();
  const ArmModel m(l.name(), l.base_link(), l.tip_link(), joints, l.tip_placement());
  Eigen::VectorXd qd(7);
  qd << 0.0, 1e-9, -1e-9, 0.05, -0.3, 2.0, -2.0;
  VectorJ F, Fs, dF;
  friction(m, qd, F, FrictionModel::kExact);
  friction(m, qd, Fs, FrictionModel::kSmooth);
  EXPECT_EQ(F(0), 0.0);
  EXPECT_NEAR(F(1), 2.0, 1e-6);   // -> +b_s at rest (3.57)
  EXPECT_NEAR(F(2), -2.0, 1e-6);
  for (int k = 3; k < 7; ++k) {
    const double v = qd(k);
    const double ref = 0.7 * v + (v > 0 ? 1 : -1) * (1.5 + 0.5 * std::exp(-std::abs(v) / 0.05));
    EXPECT_NEAR(F(k), ref, 1e-14);
    EXPECT_NEAR(Fs(k), F(k), 1e-9 + 2.0 * (1 - std::tanh(std::abs(v) / 1e-3)));
    EXPECT_GT(F(k) * v, 0.0);  // dissipative
  }
  friction_derivative(m, qd, dF, FrictionModel::kSmooth);
  for (int k = 0; k < 7; ++k) {
    const double h = 1e-8;
    Eigen::VectorXd p1 = qd, m1 = qd;
    p1(k) += h;
    m1(k) -= h;
    VectorJ Fp, Fm;
    friction(m, p1, Fp, FrictionModel::kSmooth);
    friction(m, m1, Fm, FrictionModel::kSmooth);
    EXPECT_NEAR(dF(k), (Fp(k) - Fm(k)) / (2 * h), 1e-4 * (1 + std::abs(dF(k))));
  }
}

TEST(Friction, ParametersAreValidated) {
  std::vector<Joint> joints = test::lwa3().joints();
  const ArmModel& l = test::lwa3();
  joints[2].friction.coulomb = -1.0;
  try {
    ArmModel(l.name(), l.base_link(), l.tip_link(), joints, l.tip_placement());
    FAIL() << "negative friction accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("friction.coulomb"), std::string::npos) << e.what();
  }
  joints[2].friction.coulomb = std::nan("");
  EXPECT_THROW(ArmModel(l.name(), l.base_link(), l.tip_link(), joints, l.tip_placement()), ModelError);
  joints[2].friction.coulomb = 1.0;
  joints[2].friction.smoothing_velocity = 0.0;
  EXPECT_THROW(ArmModel(l.name(), l.base_link(), l.tip_link(), joints, l.tip_placement()), ModelError);
}

}  // namespace
}  // namespace mobman
