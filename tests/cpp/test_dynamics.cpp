// Dynamics kernels against Orocos KDL (RNE inverse dynamics, ChainDynParam's
// mass matrix, Coriolis vector and gravity, ChainFdSolver_RNE) on the LWA3 and
// random chains, and physical invariants (symmetry/definiteness of M,
// skew-symmetry of Mdot - 2C, inverse o forward = identity, energy).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "mobman/dynamics/coriolis_matrix.hpp"
#include "mobman/dynamics/energy.hpp"
#include "mobman/dynamics/forward_dynamics.hpp"
#include "mobman/dynamics/gravity.hpp"
#include "mobman/dynamics/mass_matrix.hpp"
#include "mobman/dynamics/nonlinear_effects.hpp"
#include "mobman/io/kdl_chain.hpp"
#include "kdl_support.hpp"
#include "test_support.hpp"

namespace mobman {
namespace {

using test::lwa3;
using test::random_q;
using test::random_vector;
using test::to_kdl;

// The models compared: the LWA3, random chains of 1..kMaxDof joints and DH
// chains (the kernels' path for placements about x, 6, 7 and any joints).
std::vector<ArmModel> models() { return test::models(42, {1, 2, 3, 5, 7, 7, 9, 12}, {3, 6, 7, 9}); }

struct KdlSolvers {
  KDL::Chain chain;
  KDL::ChainIdSolver_RNE id;
  KDL::ChainDynParam param;
  KDL::ChainFdSolver_RNE fd;
  explicit KdlSolvers(const ArmModel& m, const KDL::Vector& g = KDL::Vector(0, 0, -9.81))
      : chain(to_kdl_chain(m)), id(chain, g), param(chain, g), fd(chain, g) {}
};

constexpr int kStates = 300;  // per model; x 13 models: ~3900 random states

TEST(Dynamics, RneaMassCoriolisGravityMatchKdl) {
  std::mt19937 rng(1);
  for (const ArmModel& m : models()) {
    KdlSolvers kdl(m);
    const int n = m.dof();
    KDL::Wrenches f_ext(kdl.chain.getNrOfSegments(), KDL::Wrench::Zero());
    for (int s = 0; s < kStates; ++s) {
      const Eigen::VectorXd q = random_q(m, rng), qd = random_vector(n, rng, 2.0), qdd = random_vector(n, rng, 5.0);
      VectorJ tau, g, h;
      MatrixJ M, C;
      rnea(m, q, qd, qdd, tau);
      KDL::JntArray t(static_cast<unsigned>(n)), cor(static_cast<unsigned>(n)), grav(static_cast<unsigned>(n));
      ASSERT_GE(kdl.id.CartToJnt(to_kdl(q), to_kdl(qd), to_kdl(qdd), f_ext, t), 0);
      EXPECT_LT((tau - t.data).cwiseAbs().maxCoeff(), 1e-9) << m.name() << " n=" << n;
      mass_matrix(m, q, M);
      KDL::JntSpaceInertiaMatrix Mk(static_cast<unsigned>(n));
      kdl.param.JntToMass(to_kdl(q), Mk);
      EXPECT_LT((M - Mk.data).cwiseAbs().maxCoeff(), 1e-9);
      kdl.param.JntToCoriolis(to_kdl(q), to_kdl(qd), cor);
      coriolis_matrix(m, q, qd, C);
      EXPECT_LT((C * qd - cor.data).cwiseAbs().maxCoeff(), 1e-9);
      kdl.param.JntToGravity(to_kdl(q), grav);
      gravity(m, q, g);
      EXPECT_LT((g - grav.data).cwiseAbs().maxCoeff(), 1e-9);
      nonlinear_effects(m, q, qd, h);
      EXPECT_LT((h - cor.data - grav.data).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(Dynamics, ForwardDynamicsMatchesKdlAndInvertsRnea) {
  std::mt19937 rng(2);
  for (const ArmModel& m : models()) {
    KdlSolvers kdl(m);
    const int n = m.dof();
    KDL::Wrenches f_ext(kdl.chain.getNrOfSegments(), KDL::Wrench::Zero());
    for (int s = 0; s < kStates; ++s) {
      const Eigen::VectorXd q = random_q(m, rng), qd = random_vector(n, rng, 2.0), tau = random_vector(n, rng, 20.0);
      VectorJ a1, a2, back;
      forward_dynamics_aba(m, q, qd, tau, a1);
      forward_dynamics_cholesky(m, q, qd, tau, a2);
      KDL::JntArray ak(static_cast<unsigned>(n));
      ASSERT_GE(kdl.fd.CartToJnt(to_kdl(q), to_kdl(qd), to_kdl(tau), f_ext, ak), 0);
      // Accelerations scale with the inverse of the smallest inertia: compare relatively.
      const double scale = 1.0 + ak.data.cwiseAbs().maxCoeff();
      EXPECT_LT((a1 - ak.data).cwiseAbs().maxCoeff() / scale, 1e-9) << m.name() << " n=" << n;
      EXPECT_LT((a2 - ak.data).cwiseAbs().maxCoeff() / scale, 1e-9);
      rnea(m, q, qd, a1, back);
      EXPECT_LT((back - tau).cwiseAbs().maxCoeff(), 1e-9);
      VectorJ def;
      forward_dynamics(m, q, qd, tau, def);
      EXPECT_LT((def - a1).cwiseAbs().maxCoeff() / scale, 1e-9);
    }
  }
}

TEST(Dynamics, MassMatrixIsSymmetricPositiveDefinite) {
  std::mt19937 rng(3);
  for (const ArmModel& m : models())
    for (int s = 0; s < 100; ++s) {
      MatrixJ M;
      mass_matrix(m, random_q(m, rng), M);
      EXPECT_EQ((M - M.transpose()).cwiseAbs().maxCoeff(), 0.0);
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M);
      EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
    }
}

// Mdot by central differences along qd: dM/dt = sum_i dM/dq_i qd_i.
MatrixJ mass_matrix_rate(const ArmModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const double h = 1e-6;
  MatrixJ Mp, Mm;
  mass_matrix(m, q + h * qd, Mp);
  mass_matrix(m, q - h * qd, Mm);
  return (Mp - Mm) / (2 * h);
}

TEST(Dynamics, MdotMinusTwoCIsSkewSymmetric) {
  std::mt19937 rng(4);
  for (const ArmModel& m : models())
    for (int s = 0; s < 100; ++s) {
      const Eigen::VectorXd q = random_q(m, rng), qd = random_vector(m.dof(), rng, 2.0);
      MatrixJ C;
      coriolis_matrix(m, q, qd, C);
      const MatrixJ N = mass_matrix_rate(m, q, qd) - 2 * C;
      const double scale = 1.0 + C.cwiseAbs().maxCoeff();
      EXPECT_LT((N + N.transpose()).cwiseAbs().maxCoeff() / scale, 1e-7) << m.name();
      EXPECT_LT(std::abs(qd.dot(N * qd)) / scale, 1e-7);
      // Christoffel form (3.53): C_kj = sum_i c_ijk qd_i, also C + C^T = Mdot.
      EXPECT_LT((C + C.transpose() - mass_matrix_rate(m, q, qd)).cwiseAbs().maxCoeff() / scale, 1e-7);
    }
}

TEST(Dynamics, EnergiesMatchTheirDefinitions) {
  std::mt19937 rng(5);
  for (const ArmModel& m : models())
    for (int s = 0; s < 50; ++s) {
      const Eigen::VectorXd q = random_q(m, rng), qd = random_vector(m.dof(), rng, 2.0);
      MatrixJ M;
      mass_matrix(m, q, M);
      EXPECT_NEAR(kinetic_energy(m, q, qd), 0.5 * qd.dot(M * qd), 1e-10 * (1 + qd.dot(M * qd)));
      // g = dP/dq (3.49), by central differences.
      VectorJ g;
      gravity(m, q, g);
      for (int i = 0; i < m.dof(); ++i) {
        const double h = 1e-6;
        Eigen::VectorXd qp = q, qm = q;
        qp(i) += h;
        qm(i) -= h;
        EXPECT_NEAR((potential_energy(m, qp) - potential_energy(m, qm)) / (2 * h), g(i), 1e-6 * (1 + g.norm()));
      }
    }
}

TEST(Dynamics, AnyGravityDirectionMatchesKdl) {
  std::mt19937 rng(6);
  const ArmModel& m = lwa3();
  const Eigen::Vector3d gv(1.5, -2.0, -9.0);
  KdlSolvers kdl(m, KDL::Vector(gv.x(), gv.y(), gv.z()));
  KDL::Wrenches f_ext(kdl.chain.getNrOfSegments(), KDL::Wrench::Zero());
  for (int s = 0; s < 100; ++s) {
    const Eigen::VectorXd q = random_q(m, rng), qd = random_vector(7, rng, 1.0), qdd = random_vector(7, rng, 3.0);
    Environment env;
    env.gravity = gv;
    VectorJ tau, g;
    rnea(m, q, qd, qdd, tau, env);
    KDL::JntArray t(7);
    kdl.id.CartToJnt(to_kdl(q), to_kdl(qd), to_kdl(qdd), f_ext, t);
    EXPECT_LT((tau - t.data).cwiseAbs().maxCoeff(), 1e-9);
    gravity(m, q, g, gv);
    VectorJ zero = VectorJ::Zero(7), g2;
    rnea(m, q, zero, zero, g2, env);
    EXPECT_LT((g - g2).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Dynamics, UniformlyAcceleratedBaseIsExtraGravity) {
  // Einstein's elevator: a base accelerating at a (no rotation) is gravity g - a.
  std::mt19937 rng(7);
  const ArmModel& m = lwa3();
  for (int s = 0; s < 100; ++s) {
    const Eigen::VectorXd q = random_q(m, rng), qd = random_vector(7, rng, 1.0), qdd = random_vector(7, rng, 3.0),
                          tau = random_vector(7, rng, 10.0);
    Environment moving, equivalent;
    moving.base.linear_acceleration = random_vector(3, rng, 5.0);
    moving.base.linear_velocity = random_vector(3, rng, 2.0);  // a constant velocity changes nothing
    equivalent.gravity = moving.gravity - moving.base.linear_acceleration;
    VectorJ t1, t2, a1, a2;
    rnea(m, q, qd, qdd, t1, moving);
    rnea(m, q, qd, qdd, t2, equivalent);
    EXPECT_LT((t1 - t2).cwiseAbs().maxCoeff(), 1e-10);
    forward_dynamics_aba(m, q, qd, tau, a1, moving);
    forward_dynamics_aba(m, q, qd, tau, a2, equivalent);
    EXPECT_LT((a1 - a2).cwiseAbs().maxCoeff(), 1e-9);
    forward_dynamics_cholesky(m, q, qd, tau, a2, moving);
    EXPECT_LT((a1 - a2).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Dynamics, RotatingBaseIsConsistentBetweenRneaAndAba) {
  std::mt19937 rng(8);
  const ArmModel& m = lwa3();
  for (int s = 0; s < 100; ++s) {
    const Eigen::VectorXd q = random_q(m, rng), qd = random_vector(7, rng, 1.0), tau = random_vector(7, rng, 10.0);
    Environment env;
    env.base.angular_velocity = random_vector(3, rng, 1.0);
    env.base.linear_velocity = random_vector(3, rng, 1.0);
    env.base.angular_acceleration = random_vector(3, rng, 2.0);
    env.base.linear_acceleration = random_vector(3, rng, 2.0);
    VectorJ qdd, back;
    forward_dynamics_aba(m, q, qd, tau, qdd, env);
    rnea(m, q, qd, qdd, back, env);
    EXPECT_LT((back - tau).cwiseAbs().maxCoeff(), 1e-9);
  }
}

}  // namespace
}  // namespace mobman
