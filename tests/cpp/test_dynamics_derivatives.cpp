// RNEA derivatives, state-space linearisation and the regressor: against
// central finite differences and against the RNEA itself.
#include <gtest/gtest.h>

#include "mobman/dynamics/forward_dynamics.hpp"
#include "mobman/dynamics/linearization.hpp"
#include "mobman/dynamics/mass_matrix.hpp"
#include "mobman/dynamics/regressor.hpp"
#include "mobman/dynamics/rnea_derivatives.hpp"
#include "test_support.hpp"

namespace mobman {
namespace {

using test::lwa3;
using test::random_q;
using test::random_vector;

// The LWA3, random chains and DH chains (placements about x).
std::vector<ArmModel> models() { return test::models(43, {1, 2, 4, 7, 12}, {3, 6, 9}); }

Environment random_environment(std::mt19937& rng) {
  Environment env;
  env.gravity = random_vector(3, rng, 10.0);
  env.base.angular_velocity = random_vector(3, rng, 1.0);
  env.base.linear_velocity = random_vector(3, rng, 1.0);
  env.base.angular_acceleration = random_vector(3, rng, 2.0);
  env.base.linear_acceleration = random_vector(3, rng, 2.0);
  return env;
}

// Column j of d rnea / d x by central differences, x one of q, qd.
template <class Perturb>
MatrixJ central_difference(int n, Perturb&& tau_at) {
  const double h = 1e-6;
  MatrixJ D(n, n);
  for (int j = 0; j < n; ++j) D.col(j) = (tau_at(j, h) - tau_at(j, -h)) / (2 * h);
  return D;
}

// Calls check(m, s, q, qd, qdd) for `samples` random states s = 0, 1, ... of
// each model, drawn from rng in turn: q within the limits, |qd| <= 2, |qdd| <= 5.
template <class Check>
void for_random_states(std::mt19937& rng, int samples, Check&& check) {
  for (const ArmModel& m : models())
    for (int s = 0; s < samples; ++s) {
      const int n = m.dof();
      const Eigen::VectorXd q = random_q(m, rng), qd = random_vector(n, rng, 2.0), qdd = random_vector(n, rng, 5.0);
      check(m, s, q, qd, qdd);
    }
}

TEST(DynamicsDerivatives, RneaDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(11);
  for_random_states(rng, 30, [&](const ArmModel& m, int s, const auto& q, const auto& qd, const auto& qdd) {
    const int n = m.dof();
    const Environment env = s % 2 ? random_environment(rng) : Environment{};
    MatrixJ dq, dv, M, M_ref;
    rnea_derivatives(m, q, qd, qdd, dq, dv, M, env);
    mass_matrix(m, q, M_ref);
    EXPECT_LT((M - M_ref).cwiseAbs().maxCoeff(), 1e-12);
    const auto at = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
      VectorJ t;
      rnea(m, qq, vv, qdd, t, env);
      return t;
    };
    const MatrixJ dq_fd = central_difference(n, [&](int j, double h) {
      Eigen::VectorXd x = q;
      x(j) += h;
      return at(x, qd);
    });
    const MatrixJ dv_fd = central_difference(n, [&](int j, double h) {
      Eigen::VectorXd x = qd;
      x(j) += h;
      return at(q, x);
    });
    const double scale = 1.0 + dq_fd.cwiseAbs().maxCoeff() + dv_fd.cwiseAbs().maxCoeff();
    EXPECT_LT((dq - dq_fd).cwiseAbs().maxCoeff() / scale, 1e-7) << m.name() << " n=" << n;
    EXPECT_LT((dv - dv_fd).cwiseAbs().maxCoeff() / scale, 1e-7) << m.name() << " n=" << n;
  });
}

TEST(DynamicsDerivatives, LinearizationMatchesFiniteDifferencesOfForwardDynamics) {
  std::mt19937 rng(12);
  for_random_states(rng, 10, [&](const ArmModel& m, int, const auto& q, const auto& qd, const auto& qdd) {
    const int n = m.dof();
    for (bool with_friction : {false, true}) {
      StateMatrix A;
      InputMatrix B;
      const auto fm = with_friction ? std::optional<FrictionModel>(FrictionModel::kSmooth) : std::nullopt;
      linearize(m, q, qd, qdd, A, B, Environment{}, fm);
      // tau0 realises qdd at (q, qd); perturb x = [q; qd] and u = tau.
      VectorJ tau0, F0;
      rnea(m, q, qd, qdd, tau0);
      const auto xdot = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
        VectorJ a, F = VectorJ::Zero(n);
        if (with_friction) friction(m, x.tail(n), F, FrictionModel::kSmooth);
        forward_dynamics(m, x.head(n), x.tail(n), u - F, a);
        Eigen::VectorXd out(2 * n);
        out << x.tail(n), a;
        return out;
      };
      Eigen::VectorXd x(2 * n);
      x << q, qd;
      Eigen::VectorXd u0 = tau0;
      if (with_friction) {
        friction(m, qd, F0, FrictionModel::kSmooth);
        u0 += F0;
      }
      const double h = 1e-6;
      Eigen::MatrixXd A_fd(2 * n, 2 * n), B_fd(2 * n, n);
      for (int j = 0; j < 2 * n; ++j) {
        Eigen::VectorXd xp = x, xm = x;
        xp(j) += h;
        xm(j) -= h;
        A_fd.col(j) = (xdot(xp, u0) - xdot(xm, u0)) / (2 * h);
      }
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd up = u0, um = u0;
        up(j) += h;
        um(j) -= h;
        B_fd.col(j) = (xdot(x, up) - xdot(x, um)) / (2 * h);
      }
      const double sa = 1.0 + A_fd.cwiseAbs().maxCoeff(), sb = 1.0 + B_fd.cwiseAbs().maxCoeff();
      EXPECT_LT((A - A_fd).cwiseAbs().maxCoeff() / sa, 1e-6) << m.name() << " friction=" << with_friction;
      EXPECT_LT((B - B_fd).cwiseAbs().maxCoeff() / sb, 1e-6);
    }
  });
}

ArmModel with_friction(const ArmModel& m, std::mt19937& rng) {
  std::vector<Joint> joints = m.joints();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (Joint& j : joints) {
    j.friction.viscous = u(rng);
    j.friction.coulomb = u(rng);
    j.friction.static_friction = j.friction.coulomb + u(rng);
    j.friction.stribeck_velocity = 0.05 * u(rng);
    j.friction.smoothing_velocity = 0.01;
  }
  return ArmModel(m.name(), m.base_link(), m.tip_link(), joints, m.tip_placement());
}

TEST(DynamicsRegressor, RegressorTimesParametersIsRneaPlusFriction) {
  std::mt19937 rng(13);
  for (const ArmModel& m0 : models()) {
    const ArmModel m = with_friction(m0, rng);
    const ParameterVector pi = dynamic_parameters(m);
    for (int s = 0; s < 50; ++s) {
      const int n = m.dof();
      const Eigen::VectorXd q = random_q(m, rng), qd = random_vector(n, rng, 2.0), qdd = random_vector(n, rng, 5.0);
      const Environment env = s % 2 ? random_environment(rng) : Environment{};
      for (FrictionModel fm : {FrictionModel::kExact, FrictionModel::kSmooth}) {
        RegressorMatrix Y;
        regressor(m, q, qd, qdd, Y, env, fm);
        ASSERT_EQ(Y.rows(), n);
        ASSERT_EQ(Y.cols(), 13 * n);
        VectorJ tau, F;
        rnea(m, q, qd, qdd, tau, env);
        friction(m, qd, F, fm);
        EXPECT_LT((Y * pi - tau - F).cwiseAbs().maxCoeff(), 1e-9 * (1 + tau.cwiseAbs().maxCoeff()));
        // Friction columns carry only friction; inertial columns only the RNEA.
        EXPECT_LT((Y.leftCols(10 * n) * pi.head(10 * n) - tau).cwiseAbs().maxCoeff(), 1e-9 * (1 + tau.cwiseAbs().maxCoeff()));
      }
    }
  }
}

TEST(DynamicsRegressor, ParametersAreTheLinkInertials) {
  const ArmModel& m = lwa3();
  const ParameterVector pi = dynamic_parameters(m);
  ASSERT_EQ(pi.size(), 13 * 7);
  for (int i = 0; i < 7; ++i) {
    const Inertial& L = m.joint(i).link;
    EXPECT_EQ(pi(10 * i), L.mass);
    EXPECT_NEAR((pi.segment<3>(10 * i + 1) - L.mass * L.com).norm(), 0.0, 1e-15);
    const Eigen::Matrix3d Io =
        L.inertia + L.mass * (L.com.squaredNorm() * Eigen::Matrix3d::Identity() - L.com * L.com.transpose());
    EXPECT_NEAR(pi(10 * i + 4), Io(0, 0), 1e-15);
    EXPECT_NEAR(pi(10 * i + 6), Io(1, 1), 1e-15);
    EXPECT_NEAR(pi(10 * i + 9), Io(2, 2), 1e-15);
  }
}

}  // namespace
}  // namespace mobman
