// Coupled dynamics of the mobile manipulator side by side: mobman and
// Pinocchio (C++ headers of the pin wheel, compiled into this program with
// the same flags as mobman), on the same 10-DOF model: the robot and
// Pinocchio's model of it (the exported URDF with a JointModelPlanar root)
// are bench/whole_body_robot.hpp's. Pinocchio's velocity [v_x, v_y, omega,
// qd_a] is mobman's nu, so both take the same nu and nud.
//
// Every peer computes the same thing (checked once at start to 1e-9
// relative, as tests/python/test_whole_body_dynamics.py does; the program
// refuses to run otherwise), on the same fixed set of random states cycled
// through, so that no result can be constant-folded (benchmarks
// whole_body_<quantity>/<peer>; bench/RESULTS.md):
//   mass_matrix  M (10 x 10)
//                mobman whole_body_mass_matrix (full symmetric);
//                Pinocchio crba (upper triangle only; its default
//                Convention::LOCAL, the faster of its two here)
//   rnea         tau = M nud + h
//                mobman whole_body_rnea; Pinocchio rnea
// and, where mobman's M time goes, whole_body_mass_matrix_arm_block/mobman: the arm's
// fixed-base mass_matrix alone (M's joint block, the first step of
// whole_body_mass_matrix).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <initializer_list>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bench_support.hpp"
#include "mobman/dynamics/mass_matrix.hpp"
#include "mobman/dynamics/whole_body_mass_matrix.hpp"
#include "mobman/plants/whole_body_plant.hpp"
#include "mobman/dynamics/whole_body_rnea.hpp"
#include "whole_body_robot.hpp"

#ifdef MOBMAN_HAVE_PINOCCHIO
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#endif

namespace {

using mobman_bench::kSamples;
using mobman_bench::Bench;
using mobman_bench::register_peers;
using mobman_bench::time_writes;

struct Fixture : mobman_bench::WholeBodyRobot {
  std::vector<Eigen::VectorXd> nu, nud;  // as the tests draw them: |v|, |omega| <= 1.5, |qd_a| <= 1, |nud| <= 3

  Fixture() {
    const int n = model.configuration_size();
    for (int s = 0; s < kSamples; ++s) {
      Eigen::VectorXd v(n), a(n);
      for (int i = 0; i < n; ++i) {
        v(i) = std::uniform_real_distribution<double>(i < 3 ? -1.5 : -1.0, i < 3 ? 1.5 : 1.0)(rng);
        a(i) = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
      }
      nu.push_back(v);
      nud.push_back(a);
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

// The peers must compute the same numbers, or the timings compare different work.
bool peers_agree() {
  Fixture& f = fixture();
  if (!f.urdf_is_pythons("bench_whole_body_dynamics")) return false;
#ifdef MOBMAN_HAVE_PINOCCHIO
  const int n = f.model.configuration_size();
  if (f.pin_model.nv != n) {
    std::fprintf(stderr, "bench_whole_body_dynamics: Pinocchio's model has nv %d (expected %d)\n", f.pin_model.nv, n);
    return false;
  }
  pinocchio::Data data(f.pin_model);
  double err_M = 0.0, err_tau = 0.0;
  for (int s = 0; s < kSamples; ++s) {
    mobman::WholeBodyMassMatrix M(n, n);
    mobman::whole_body_mass_matrix(f.model, f.q[s], M);
    mobman::WholeBodyVelocity tau(n);
    mobman::whole_body_rnea(f.model, f.q[s], f.nu[s], f.nud[s], tau);
    pinocchio::crba(f.pin_model, data, f.q_pin[s]);
    const Eigen::MatrixXd Mp = data.M.selfadjointView<Eigen::Upper>();
    err_M = std::max(err_M, (M - Mp).cwiseAbs().maxCoeff() / Mp.cwiseAbs().maxCoeff());
    const Eigen::VectorXd& tp = pinocchio::rnea(f.pin_model, data, f.q_pin[s], f.nu[s], f.nud[s]);
    err_tau = std::max(err_tau, (tau - tp).cwiseAbs().maxCoeff() / std::max(1.0, tp.cwiseAbs().maxCoeff()));
  }
  std::fprintf(stderr, "peers agree: M within %.3g, tau within %.3g (relative) over %d states (limit 1e-9)\n", err_M,
               err_tau, kSamples);
  return err_M < 1e-9 && err_tau < 1e-9;
#else
  return true;
#endif
}

// ------------------------------------------------------------------- mobman
void mass_matrix_mobman(benchmark::State& st) {
  Fixture& f = fixture();
  const int n = f.model.configuration_size();
  mobman::WholeBodyMassMatrix M(n, n);
  time_writes<kSamples>(st, M.data(), [&](unsigned s) { mobman::whole_body_mass_matrix(f.model, f.q[s], M); });
}

void mass_matrix_arm_block_mobman(benchmark::State& st) {
  Fixture& f = fixture();
  const int n = f.model.arm_dof();
  mobman::MatrixJ M;
  time_writes<kSamples>(st, M.data(), [&](unsigned s) { mobman::mass_matrix(f.model.arm(), f.q[s].tail(n), M); });
}

void rnea_mobman(benchmark::State& st) {
  Fixture& f = fixture();
  mobman::WholeBodyVelocity tau(f.model.configuration_size());
  time_writes<kSamples>(st, tau.data(), [&](unsigned s) { mobman::whole_body_rnea(f.model, f.q[s], f.nu[s], f.nud[s], tau); });
}

// One derivative of the coupled plant (what RK4 calls 4x per period): M with
// the momentum matrix, the RNEA, the load-coupled solve, the drive.
void plant_derivative_mobman(benchmark::State& st) {
  Fixture& f = fixture();
  const mobman::WholeBodyPlant plant(f.model);
  std::vector<mobman::WholeBodyPlant::State> x(kSamples);
  for (int s = 0; s < kSamples; ++s)
    x[static_cast<size_t>(s)] = mobman::WholeBodyPlant::state(f.q[s], f.nu[s], Eigen::Vector2d(3.0, -2.0));
  const mobman::WholeBodyPlant::Input u = (mobman::WholeBodyPlant::Input() << 8.0, 6.0, 5, -4, 3, -2, 1, 0.5, -0.2).finished();
  mobman::WholeBodyPlant::State dx;
  time_writes<kSamples>(st, dx.data(), [&](unsigned s) { dx = plant.derivative(x[s], u, 0.0); });
}

#ifdef MOBMAN_HAVE_PINOCCHIO
// ---------------------------------------------------------------- Pinocchio
void mass_matrix_pinocchio(benchmark::State& st) {
  Fixture& f = fixture();
  pinocchio::Data data(f.pin_model);
  time_writes<kSamples>(st, data.M.data(), [&](unsigned s) { pinocchio::crba(f.pin_model, data, f.q_pin[s]); });
}

void rnea_pinocchio(benchmark::State& st) {
  Fixture& f = fixture();
  pinocchio::Data data(f.pin_model);
  time_writes<kSamples>(st, data.tau.data(),
              [&](unsigned s) { pinocchio::rnea(f.pin_model, data, f.q_pin[s], f.nu[s], f.nud[s]); });
}
#else
constexpr Bench mass_matrix_pinocchio = nullptr, rnea_pinocchio = nullptr;  // not built
#endif


}  // namespace

int main(int argc, char** argv) {
  try {
    if (!peers_agree()) {
      std::fprintf(stderr, "bench_whole_body_dynamics: the peers disagree; the timings would compare different work\n");
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_whole_body_dynamics: %s\n", e.what());
    return 1;
  }
  register_peers("whole_body_mass_matrix", {{"mobman", mass_matrix_mobman}, {"pinocchio", mass_matrix_pinocchio}});
  register_peers("whole_body_mass_matrix_arm_block", {{"mobman", mass_matrix_arm_block_mobman}});
  register_peers("whole_body_rnea", {{"mobman", rnea_mobman}, {"pinocchio", rnea_pinocchio}});
  register_peers("whole_body_plant_derivative", {{"mobman", plant_derivative_mobman}});
  benchmark::AddCustomContext("mobman_flags", MOBMAN_BENCH_FLAGS);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
