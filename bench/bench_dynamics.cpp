// Dynamics kernels of mobman side by side with Pinocchio (header-only, from
// the `pin` wheel, when built with MOBMAN_PIN_PREFIX) and Orocos KDL (Debian's
// liborocos-kdl) on the LWA3. Each benchmark cycles through 64 random states.
//   cmake -S . -B build/bench -DMOBMAN_BUILD_BENCH=ON -DMOBMAN_PIN_PREFIX=<venv>/lib/python3.11/site-packages/cmeel.prefix
//   cmake --build build/bench -j2 --target bench_dynamics && build/bench/bench/bench_dynamics
#include <benchmark/benchmark.h>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <random>

#include "mobman/dynamics/coriolis_matrix.hpp"
#include "mobman/dynamics/energy.hpp"
#include "mobman/dynamics/forward_dynamics.hpp"
#include "mobman/dynamics/friction.hpp"
#include "mobman/dynamics/gravity.hpp"
#include "mobman/dynamics/linearization.hpp"
#include "mobman/dynamics/mass_matrix.hpp"
#include "mobman/dynamics/nonlinear_effects.hpp"
#include "mobman/dynamics/regressor.hpp"
#include "mobman/dynamics/rnea_derivatives.hpp"
#include "mobman/io/kdl_chain.hpp"
#include "mobman/io/urdf.hpp"

#ifdef MOBMAN_HAVE_PINOCCHIO
#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/energy.hpp>
#include <pinocchio/algorithm/regressor.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#endif

namespace {

using namespace mobman;
using Vec7 = Eigen::Matrix<double, 7, 1>;

const ArmModel& arm() {
  static const ArmModel m = load_urdf_file(MOBMAN_LWA3_URDF, "base_link", "flange");
  return m;
}

// The program's one T, built on first use: the states and the peers' solvers.
template <class T>
T& instance() {
  static T t;
  return t;
}

struct States {
  static constexpr int kCount = 64;
  std::array<Vec7, kCount> q, qd, qdd, tau;
  States() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < kCount; ++k)
      for (int i = 0; i < 7; ++i) {
        q[k](i) = 3.0 * u(rng);
        qd[k](i) = u(rng);
        qdd[k](i) = 3.0 * u(rng);
        tau[k](i) = 10.0 * u(rng);
      }
  }
};

#define MOBMAN_BENCH(name, ...)                       \
  void name(benchmark::State& st) {                    \
    const ArmModel& m = arm();                         \
    const States& s = instance<States>();              \
    int k = 0;                                         \
    for (auto _ : st) {                                \
      const auto& q = s.q[k];                          \
      const auto& qd = s.qd[k];                        \
      const auto& qdd = s.qdd[k];                      \
      const auto& tau = s.tau[k];                      \
      (void)q, (void)qd, (void)qdd, (void)tau, (void)m; \
      __VA_ARGS__;                                     \
      k = (k + 1) % States::kCount;                    \
    }                                                  \
  }                                                    \
  BENCHMARK(name);

// A kernel with one output: `out`, of type Type, declared in the loop (as a
// caller's would be) and kept from the optimiser.
#define MOBMAN_BENCH_OUT(name, Type, ...) \
  MOBMAN_BENCH(name, {                    \
    Type out;                             \
    __VA_ARGS__;                          \
    benchmark::DoNotOptimize(out);        \
  })

MOBMAN_BENCH_OUT(mobman_rnea, VectorJ, rnea(m, q, qd, qdd, out))
MOBMAN_BENCH_OUT(mobman_mass_matrix, MatrixJ, mass_matrix(m, q, out))
MOBMAN_BENCH_OUT(mobman_coriolis_matrix, MatrixJ, coriolis_matrix(m, q, qd, out))
MOBMAN_BENCH_OUT(mobman_gravity, VectorJ, gravity(m, q, out))
MOBMAN_BENCH_OUT(mobman_nonlinear_effects, VectorJ, nonlinear_effects(m, q, qd, out))
// C(q, qd) qd alone, the quantity KDL's ChainDynParam::JntToCoriolis returns:
// the nonlinear effects without gravity.
MOBMAN_BENCH(mobman_coriolis_vector, {
  static const Environment no_gravity{Eigen::Vector3d::Zero()};
  VectorJ c;
  nonlinear_effects(m, q, qd, c, no_gravity);
  benchmark::DoNotOptimize(c);
})
MOBMAN_BENCH_OUT(mobman_forward_dynamics_aba, VectorJ, forward_dynamics_aba(m, q, qd, tau, out))
MOBMAN_BENCH_OUT(mobman_forward_dynamics_cholesky, VectorJ, forward_dynamics_cholesky(m, q, qd, tau, out))
MOBMAN_BENCH(mobman_kinetic_energy, benchmark::DoNotOptimize(kinetic_energy(m, q, qd)))
MOBMAN_BENCH(mobman_potential_energy, benchmark::DoNotOptimize(potential_energy(m, q)))
MOBMAN_BENCH_OUT(mobman_friction, VectorJ, friction(m, qd, out, FrictionModel::kSmooth))
MOBMAN_BENCH(mobman_rnea_derivatives, {
  MatrixJ dq, dv, M;
  rnea_derivatives(m, q, qd, qdd, dq, dv, M);
  benchmark::DoNotOptimize(dq);
  benchmark::DoNotOptimize(dv);
})
MOBMAN_BENCH(mobman_linearize, {
  StateMatrix A;
  InputMatrix B;
  linearize(m, q, qd, qdd, A, B);
  benchmark::DoNotOptimize(A);
  benchmark::DoNotOptimize(B);
})
MOBMAN_BENCH_OUT(mobman_regressor, RegressorMatrix, regressor(m, q, qd, qdd, out))

// ------------------------------------------------------------------- KDL
struct Kdl {
  KDL::Chain chain = to_kdl_chain(arm());
  KDL::ChainIdSolver_RNE id{chain, KDL::Vector(0, 0, -9.81)};
  KDL::ChainDynParam param{chain, KDL::Vector(0, 0, -9.81)};
  KDL::ChainFdSolver_RNE fd{chain, KDL::Vector(0, 0, -9.81)};
  KDL::Wrenches f_ext = KDL::Wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero());
  std::array<KDL::JntArray, States::kCount> q, qd, qdd, tau;
  KDL::JntArray out{7};
  KDL::JntSpaceInertiaMatrix M{7};
  Kdl() {
    const States& s = instance<States>();
    for (int k = 0; k < States::kCount; ++k) {
      q[k] = qd[k] = qdd[k] = tau[k] = KDL::JntArray(7);
      q[k].data = s.q[k];
      qd[k].data = s.qd[k];
      qdd[k].data = s.qdd[k];
      tau[k].data = s.tau[k];
    }
  }
};

#define KDL_BENCH(name, ...)        \
  void name(benchmark::State& st) {  \
    Kdl& K = instance<Kdl>();        \
    int k = 0;                       \
    for (auto _ : st) {              \
      __VA_ARGS__;                   \
      benchmark::DoNotOptimize(K.out); \
      k = (k + 1) % States::kCount;  \
    }                                \
  }                                  \
  BENCHMARK(name);

KDL_BENCH(kdl_rnea, K.id.CartToJnt(K.q[k], K.qd[k], K.qdd[k], K.f_ext, K.out))
KDL_BENCH(kdl_mass_matrix, K.param.JntToMass(K.q[k], K.M))
KDL_BENCH(kdl_coriolis_vector, K.param.JntToCoriolis(K.q[k], K.qd[k], K.out))
KDL_BENCH(kdl_gravity, K.param.JntToGravity(K.q[k], K.out))
KDL_BENCH(kdl_forward_dynamics, K.fd.CartToJnt(K.q[k], K.qd[k], K.tau[k], K.f_ext, K.out))

// ------------------------------------------------------------- Pinocchio
#ifdef MOBMAN_HAVE_PINOCCHIO
struct Pin {
  pinocchio::Model model;
  pinocchio::Data data;
  Pin() : model(build()), data(model) {}
  static pinocchio::Model build() {
    // The same chain: revolute-z joints at the placements P_{i-1}, inertias
    // in the link (joint) frames.
    pinocchio::Model model;
    const ArmModel& a = arm();
    pinocchio::JointIndex parent = 0;
    for (int i = 0; i < a.dof(); ++i) {
      const Joint& j = a.joint(i);
      const pinocchio::SE3 P(j.placement.R, j.placement.p);
      parent = model.addJoint(parent, pinocchio::JointModelRZ(), P, j.name);
      model.appendBodyToJoint(parent, pinocchio::Inertia(j.link.mass, j.link.com, j.link.inertia),
                              pinocchio::SE3::Identity());
    }
    return model;
  }
};

#define PIN_BENCH(name, ...)            \
  void name(benchmark::State& st) {      \
    Pin& P = instance<Pin>();            \
    const States& s = instance<States>(); \
    int k = 0;                           \
    for (auto _ : st) {                  \
      __VA_ARGS__;                       \
      k = (k + 1) % States::kCount;      \
    }                                    \
  }                                      \
  BENCHMARK(name);

PIN_BENCH(pinocchio_rnea, benchmark::DoNotOptimize(pinocchio::rnea(P.model, P.data, s.q[k], s.qd[k], s.qdd[k])))
PIN_BENCH(pinocchio_mass_matrix, benchmark::DoNotOptimize(pinocchio::crba(P.model, P.data, s.q[k])))
PIN_BENCH(pinocchio_coriolis_matrix,
          benchmark::DoNotOptimize(pinocchio::computeCoriolisMatrix(P.model, P.data, s.q[k], s.qd[k])))
PIN_BENCH(pinocchio_gravity, benchmark::DoNotOptimize(pinocchio::computeGeneralizedGravity(P.model, P.data, s.q[k])))
PIN_BENCH(pinocchio_nonlinear_effects,
          benchmark::DoNotOptimize(pinocchio::nonLinearEffects(P.model, P.data, s.q[k], s.qd[k])))
PIN_BENCH(pinocchio_forward_dynamics_aba,
          benchmark::DoNotOptimize(pinocchio::aba(P.model, P.data, s.q[k], s.qd[k], s.tau[k])))
PIN_BENCH(pinocchio_kinetic_energy,
          benchmark::DoNotOptimize(pinocchio::computeKineticEnergy(P.model, P.data, s.q[k], s.qd[k])))
PIN_BENCH(pinocchio_potential_energy,
          benchmark::DoNotOptimize(pinocchio::computePotentialEnergy(P.model, P.data, s.q[k])))
PIN_BENCH(pinocchio_rnea_derivatives, {
  pinocchio::computeRNEADerivatives(P.model, P.data, s.q[k], s.qd[k], s.qdd[k]);
  benchmark::DoNotOptimize(P.data.dtau_dq);
})
PIN_BENCH(pinocchio_regressor,
          benchmark::DoNotOptimize(pinocchio::computeJointTorqueRegressor(P.model, P.data, s.q[k], s.qd[k], s.qdd[k])))
#endif

}  // namespace

BENCHMARK_MAIN();
