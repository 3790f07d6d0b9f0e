// The direct form of MRAC for the plant 1/(m s^2) (control/adaptive/direct_mrac.hpp):
// with the true parameters and adaptation off the closed loop is W_m; with
// wrong initial parameters the tracking error goes to zero and, under a
// persistently exciting reference, the parameters go to theta*; the
// parameters never leave their set; the adaptation has the stabilising sign;
// the hot path does not allocate; bad options are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "alloc_counter.hpp"
#include "mobman/control/adaptive/direct_mrac.hpp"
#include "mobman/model/model_error.hpp"
#include "mobman/sim/integrators.hpp"
#include "mobman/experiments/planar_mrac.hpp"

namespace mobman {
namespace {

// (4.1), lambda = 1, p0 = 1, priors [100, 250], 175, box margin 0.25, no
// sigma-modification, no dead zone (the options have no defaults: every field is set).
DirectMracOptions seed_direct_options() {
  DirectMracOptions o;
  o.model.wn = 10.0;
  o.model.zeta = 0.707;
  o.lambda = 1.0;
  o.spr_pole = 1.0;
  o.parametrization = DirectParametrization::kFull;
  o.mass_initial = 175.0;
  o.mass_lower = 100.0;
  o.mass_upper = 250.0;
  o.box_margin = 0.25;
  o.sigma = 0.0;
  o.dead_zone = 0.0;
  return o;
}

DirectMracOptions full_options(double gamma = 0.02) {
  DirectMracOptions o = seed_direct_options();
  o.gamma = ParameterVector::Constant(4, gamma);
  return o;
}

DirectMracOptions structured_options(double gamma = 1.0) {
  DirectMracOptions o = seed_direct_options();
  o.parametrization = DirectParametrization::kStructured;
  o.gamma = ParameterVector::Constant(1, gamma);
  return o;
}

// Plant y = u/(m s^2) with the controller integrated alongside (RK4, 1 ms,
// the controller's constrain() after each step, as sim/loop.hpp does).
struct Axis {
  using X = Eigen::Matrix<double, 2 + DirectMrac::kStates, 1>;  // y, dy, controller
  const DirectMrac& mrac;
  double m;
  X x;
  Axis(const DirectMrac& c, double mass) : mrac(c), m(mass) { x << 0.0, 0.0, c.initial_state(); }
  DirectMrac::State controller() const { return x.tail<DirectMrac::kStates>(); }
  template <class R>
  void step(R&& r, double t, double h) {
    auto f = [&](const X& s, double tt) {
      const DirectMrac::State c = s.template tail<DirectMrac::kStates>();
      const double u = mrac.control(c, s(0), r(tt));
      X d;
      d << s(1), u / m, mrac.derivative(c, u, s(0), r(tt));
      return d;
    };
    x = sim::rk4_step(f, x, t, h);
    x.tail<DirectMrac::kStates>() = mrac.constrain(controller());
  }
  double e1() const { return DirectMrac::tracking_error(controller(), x(0)); }
  DirectMrac::Parameters theta() const { return DirectMrac::parameters(controller()); }
};

// Two sinusoids: sufficiently rich of order 4 for the four parameters. The
// frequencies are near wn: below it y ~ r and theta3, c0 are hard to tell apart
// (y - r = (W_m - 1) r is small), so the convergence is slow.
double rich(double t) { return std::sin(2.0 * t) + std::sin(7.0 * t); }

TEST(DirectMrac, IdealParametersAreTheMatchingGains) {
  const DirectMrac mrac(full_options());
  const MrcGains g = MrcGains::matching(mrac.model(), 1.0, 150.0);
  EXPECT_EQ(mrac.ideal(150.0), DirectMrac::Parameters(g.theta1, g.theta2, g.theta3, g.c0));
  EXPECT_NEAR(mrac.implied_mass(mrac.ideal(123.4)), 123.4, 1e-10);
  EXPECT_EQ(DirectMrac::parameters(mrac.initial_state()), mrac.ideal(175.0));
}

TEST(DirectMrac, WithTheIdealParametersAndAdaptationOffTheClosedLoopIsTheReferenceModel) {
  for (const DirectMracOptions& base : {full_options(), structured_options()}) {
    for (double lambda : {1.0, 3.0}) {
      for (double p0 : {1.0, 10.0}) {
        DirectMracOptions o = base;
        o.lambda = lambda;
        o.spr_pole = p0;
        o.mass_initial = 150.0;
        DirectMrac mrac(o);
        mrac.set_frozen(true);
        const ReferenceModel wm = o.model.model();
        Axis axis(mrac, 150.0);
        const double h = 1e-3;
        double worst = 0.0, worst_wrong = 0.0;
        for (int k = 0; k < 5000; ++k) {
          axis.step([](double) { return 1.0; }, k * h, h);
          worst = std::max(worst, std::abs(axis.x(0) - wm.step_response((k + 1) * h)));
        }
        EXPECT_LT(worst, 1e-6) << lambda << " " << p0;
        // The check can fail: the same loop with the plant 20 % heavier departs.
        Axis wrong(mrac, 180.0);
        for (int k = 0; k < 5000; ++k) {
          wrong.step([](double) { return 1.0; }, k * h, h);
          worst_wrong = std::max(worst_wrong, std::abs(wrong.x(0) - wm.step_response((k + 1) * h)));
        }
        EXPECT_GT(worst_wrong, 1e-3);
      }
    }
  }
}

TEST(DirectMrac, WrongInitialParametersTrackingErrorVanishesAndParametersConverge) {
  const DirectMrac mrac(full_options());
  Axis axis(mrac, 150.0);
  const double h = 1e-3;
  const DirectMrac::Parameters truth = mrac.ideal(150.0);
  double late = 0.0, early = 0.0;
  for (int k = 0; k < 600000; ++k) {
    axis.step(rich, k * h, h);
    if (k < 20000) early = std::max(early, std::abs(axis.e1()));
    if (k >= 580000) late = std::max(late, std::abs(axis.e1()));
  }
  EXPECT_GT(early, 1e-4);          // the wrong parameters are visible in the tracking error...
  EXPECT_LT(late, 1e-2 * early);   // ...which vanishes
  const DirectMrac::Parameters theta = axis.theta();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(theta(i), truth(i), 0.01 * std::abs(truth(i))) << i;
  EXPECT_NEAR(mrac.implied_mass(theta), 150.0, 1.5);
}

TEST(DirectMrac, StructuredFormConvergesToTheMass) {
  const DirectMrac mrac(structured_options());
  Axis axis(mrac, 150.0);
  const double h = 1e-3;
  for (int k = 0; k < 30000; ++k) axis.step(rich, k * h, h);
  EXPECT_NEAR(mrac.implied_mass(axis.theta()), 150.0, 1.5);
  EXPECT_TRUE(mrac.contains(axis.theta()));
  EXPECT_LT(std::abs(axis.e1()), 1e-4);
}

TEST(DirectMrac, AdaptationHasTheStabilisingSign) {
  // dtheta/dt = -Gamma e1 phi (sgn 1/m = +1): output above the model (e1 > 0)
  // with positive regressors must lower every parameter. A law with the
  // opposite sign fails here, and in the convergence tests above (the
  // parameters then run to the box instead of to theta*).
  for (const DirectMracOptions& o : {full_options(), structured_options()}) {
    const DirectMrac mrac(o);
    DirectMrac::State x = mrac.initial_state();
    x.segment<4>(2) << 0.3, 0.5, 0.7, 0.9;  // phi
    x(6) = 0.0;                              // y_m
    const DirectMrac::State up = mrac.derivative(x, 0.0, 0.01, 0.0), down = mrac.derivative(x, 0.0, -0.01, 0.0);
    const DirectMrac::Parameters b = mrac.ideal(1.0) - mrac.ideal(0.0);
    if (o.parametrization == DirectParametrization::kFull) {
      for (int i = 0; i < 4; ++i) {
        EXPECT_LT(up(8 + i), 0.0) << i;
        EXPECT_GT(down(8 + i), 0.0) << i;
      }
    } else {
      // Along b: p_dot = -gamma e1 b^T phi.
      EXPECT_LT(up.tail<4>().dot(b), 0.0);
      EXPECT_GT(down.tail<4>().dot(b), 0.0);
    }
  }
  // And the parameter error shrinks from 175 kg towards 150 kg.
  const DirectMrac mrac(full_options());
  Axis axis(mrac, 150.0);
  const DirectMrac::Parameters truth = mrac.ideal(150.0);
  const auto distance = [&](const DirectMrac::Parameters& th) {
    return ((th - truth).array() / truth.array().abs().max(1.0)).matrix().norm();
  };
  const double d0 = distance(axis.theta());
  for (int k = 0; k < 200000; ++k) axis.step(rich, k * 1e-3, 1e-3);
  EXPECT_LT(distance(axis.theta()), 0.5 * d0);
}

TEST(DirectMrac, ParametersNeverLeaveTheirSet) {
  std::mt19937 rng(11);
  int touched_runs = 0;
  std::uniform_real_distribution<double> mass(100.0, 250.0), amp(0.2, 3.0), freq(0.2, 5.0);
  for (int trial = 0; trial < 6; ++trial) {
    for (DirectMracOptions o : {full_options(0.2), structured_options(2.0)}) {
      o.box_margin = 0.05;  // a tight box, so that the projection acts
      o.mass_initial = mass(rng);
      const DirectMrac mrac(o);
      Axis axis(mrac, trial % 2 ? 250.0 : 100.0);  // truth on the bound: estimates pushed against it
      const double a1 = amp(rng), a2 = amp(rng), f1 = freq(rng), f2 = freq(rng);
      auto r = [&](double t) { return a1 * std::sin(f1 * t) + a2 * std::cos(f2 * t) + (t > 3.0 ? 1.0 : 0.0); };
      bool touched = false;
      for (int k = 0; k < 8000; ++k) {
        axis.step(r, k * 1e-3, 1e-3);
        const DirectMrac::Parameters th = axis.theta();
        ASSERT_TRUE(mrac.contains(th, 1e-12)) << trial << " step " << k << ": " << th.transpose();
        for (int i = 0; i < 4; ++i)
          touched |= std::abs(th(i) - mrac.lower()(i)) < 1e-9 || std::abs(th(i) - mrac.upper()(i)) < 1e-9;
      }
      if (o.parametrization == DirectParametrization::kStructured) {
        const double p = mrac.implied_mass(axis.theta());
        EXPECT_GE(p, 100.0 - 1e-9);
        EXPECT_LE(p, 250.0 + 1e-9);
      }
      touched_runs += touched;
    }
  }
  EXPECT_GT(touched_runs, 0);  // the projection was active (the test exercises it)
}

TEST(DirectMrac, RefusesBadOptions) {
  DirectMracOptions o = full_options();
  o.spr_pole = 14.2;  // >= 2 zeta wn = 14.14: W_m L not SPR
  EXPECT_THROW(DirectMrac{o}, ModelError);
  o = full_options();
  o.spr_pole = 0.0;
  EXPECT_THROW(DirectMrac{o}, ModelError);
  o = full_options();
  o.lambda = -1.0;
  EXPECT_THROW(DirectMrac{o}, ModelError);
  o = full_options();
  o.gamma = ParameterVector::Constant(1, 1.0);  // full form needs 4
  EXPECT_THROW(DirectMrac{o}, ModelError);
  o = full_options();
  o.gamma(2) = 0.0;
  EXPECT_THROW(DirectMrac{o}, ModelError);
  o = full_options();
  o.box_margin = 0.0;
  EXPECT_THROW(DirectMrac{o}, ModelError);
  o = full_options();
  o.mass_initial = 260.0;
  EXPECT_THROW(DirectMrac{o}, ModelError);
  o = full_options();
  o.mass_lower = 0.0;
  EXPECT_THROW(DirectMrac{o}, ModelError);
  o = structured_options();
  o.gamma = ParameterVector::Constant(4, 1.0);
  EXPECT_THROW(DirectMrac{o}, ModelError);
  try {
    o = full_options();
    o.spr_pole = 20.0;
    DirectMrac m(o);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("spr_pole"), std::string::npos);
  }
}

TEST(DirectMrac, TheHotPathDoesNotAllocate) {
  const DirectMrac mrac(full_options());
  Axis axis(mrac, 150.0);
  const std::size_t before = test::allocation_count();
  for (int k = 0; k < 1000; ++k) axis.step(rich, k * 1e-3, 1e-3);
  EXPECT_EQ(test::allocation_count() - before, 0u);
}

TEST(PlanarDirectMrac, WithTheIdealParametersTheStepIsTheReferenceModel) {
  PlanarDirectMracOptions o;
  o.mass = full_options();
  o.inertia = full_options();
  o.inertia.mass_initial = 5.469;
  o.inertia.mass_lower = 3.125;
  o.inertia.mass_upper = 7.813;
  const PlanarPlantOptions plant{150.0, 4.25, std::nullopt};
  const PlanarDirectMrac c(o);
  const ReferenceModel wm = o.mass.model.model();
  StepOptions step;  // 1 m for 5000 periods of 1 ms
  step.size = 1.0;
  step.duration = 5.0;
  const sim::RunResult res = planar_direct_step_response(plant, o, c.axis(0).ideal(150.0), step, 1e-3);
  ASSERT_TRUE(res.ok());
  ASSERT_EQ(res.steps_done, 5000);
  const sim::Log& log = res.log;
  const auto& t = log.channel("t").data;
  const auto& pose = log.channel("pose").data;
  double worst = 0.0;
  for (size_t k = 0; k < t.size(); ++k) worst = std::max(worst, std::abs(pose[3 * k] - wm.step_response(t[k])));
  EXPECT_LT(worst, 1e-6);
  const sim::RunResult off = planar_direct_step_response(plant, o, c.axis(0).ideal(200.0), step, 1e-3);
  ASSERT_TRUE(off.ok());
  double worst_off = 0.0;
  for (size_t k = 0; k < t.size(); ++k)
    worst_off = std::max(worst_off, std::abs(off.log.channel("pose").data[3 * k] - wm.step_response(t[k])));
  EXPECT_GT(worst_off, 1e-3);
}

}  // namespace
}  // namespace mobman
