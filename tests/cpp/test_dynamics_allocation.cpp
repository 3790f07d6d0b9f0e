// The dynamics kernels never touch the heap: 10,000 calls of each, with every
// allocation of the test program counted (alloc_counter.hpp).
#include <gtest/gtest.h>

#include <cstdlib>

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
#include "mobman/sim/integrators.hpp"
#include "alloc_counter.hpp"
#include "test_support.hpp"

namespace mobman {
namespace {

using Vec7 = Eigen::Matrix<double, 7, 1>;

// Allocations during `calls` calls of f.
template <class F>
long allocations(F&& f, int calls = 10000) {
  const std::size_t before = test::allocation_count();
  for (int k = 0; k < calls; ++k) f(k);
  return static_cast<long>(test::allocation_count() - before);
}

class DynamicsAlloc : public ::testing::Test {
 protected:
  const ArmModel& m = test::lwa3();
  Vec7 q = (Vec7() << 0.1, 0.5, -0.3, 1.2, 0.2, -0.7, 0.4).finished();
  Vec7 qd = Vec7::Constant(0.3), qdd = Vec7::Constant(-0.5), tau = Vec7::Constant(2.0);
  Environment env = [] {
    Environment e;
    e.base.angular_velocity << 0.1, 0.2, 0.3;
    e.base.linear_acceleration << 1.0, 0.0, 0.0;
    return e;
  }();
  // Vary the input a little so that nothing is hoisted out of the loop.
  Vec7 at(int k) const { return q + Vec7::Constant(1e-6 * k); }
};

TEST_F(DynamicsAlloc, CountingWorks) {
  // volatile: the compiler may otherwise elide a new/delete pair.
  EXPECT_EQ(allocations([](int) {
              int* volatile p = new int(1);
              delete p;
            }, 10), 10);
  EXPECT_EQ(allocations([](int) {
              void* volatile p = std::malloc(16);
              std::free(p);
            }, 10), 10);
}

TEST_F(DynamicsAlloc, EveryKernelIsAllocationFree) {
  VectorJ v;
  MatrixJ M, M2, M3;
  StateMatrix A;
  InputMatrix B;
  RegressorMatrix Y;
  double sink = 0.0;
  EXPECT_EQ(allocations([&](int k) { rnea(m, at(k), qd, qdd, v, env); }), 0) << "rnea";
  EXPECT_EQ(allocations([&](int k) { mass_matrix(m, at(k), M); }), 0) << "mass_matrix";
  EXPECT_EQ(allocations([&](int k) { coriolis_matrix(m, at(k), qd, M); }), 0) << "coriolis_matrix";
  EXPECT_EQ(allocations([&](int k) { gravity(m, at(k), v); }), 0) << "gravity";
  EXPECT_EQ(allocations([&](int k) { nonlinear_effects(m, at(k), qd, v, env); }), 0) << "nonlinear_effects";
  EXPECT_EQ(allocations([&](int k) { forward_dynamics(m, at(k), qd, tau, v, env); }), 0) << "forward_dynamics";
  EXPECT_EQ(allocations([&](int k) { forward_dynamics_aba(m, at(k), qd, tau, v, env); }), 0) << "aba";
  EXPECT_EQ(allocations([&](int k) { forward_dynamics_cholesky(m, at(k), qd, tau, v, env); }), 0) << "cholesky";
  EXPECT_EQ(allocations([&](int k) { sink += kinetic_energy(m, at(k), qd, env.base); }), 0) << "kinetic_energy";
  EXPECT_EQ(allocations([&](int k) { sink += potential_energy(m, at(k)); }), 0) << "potential_energy";
  EXPECT_EQ(allocations([&](int k) { friction(m, at(k), v, FrictionModel::kSmooth); }), 0) << "friction";
  EXPECT_EQ(allocations([&](int k) { friction_derivative(m, at(k), v); }), 0) << "friction_derivative";
  EXPECT_EQ(allocations([&](int k) { rnea_derivatives(m, at(k), qd, qdd, M, M2, M3, env); }), 0) << "derivatives";
  EXPECT_EQ(allocations([&](int k) { linearize(m, at(k), qd, qdd, A, B, env, FrictionModel::kSmooth); }), 0)
      << "linearize";
  EXPECT_EQ(allocations([&](int k) { regressor(m, at(k), qd, qdd, Y, env); }), 0) << "regressor";
  EXPECT_EQ(allocations([&](int) { sink += dynamic_parameters(m)(0); }), 0) << "dynamic_parameters";
  EXPECT_TRUE(std::isfinite(sink));
}

TEST_F(DynamicsAlloc, Rk4StepOfTheArmIsAllocationFree) {
  using State = Eigen::Matrix<double, 14, 1>;
  const auto f = [&](const State& x, double) noexcept {
    VectorJ a;
    forward_dynamics(m, x.head<7>(), x.tail<7>(), tau, a);
    State dx;
    dx << x.tail<7>(), a;
    return dx;
  };
  State x0, x;
  x0 << q, qd;
  x = x0;
  // Restart every second of simulated time (under constant torques the arm spins up).
  EXPECT_EQ(allocations([&](int k) { x = sim::rk4_step(f, k % 1000 ? x : x0, k * 1e-3, 1e-3); }), 0);
  EXPECT_TRUE(x.allFinite());
}

}  // namespace
}  // namespace mobman
