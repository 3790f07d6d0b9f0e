// Traction (docs/traction.md): one tyre-force evaluation of the four wheels,
// and 100 s of the split-mu run at 1 kHz (4 RK4 substeps, the MRAC with the
// coordinated cut, the log recorded), the configuration of data/traction.toml.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>

#include "mobman/base/tyre_model.hpp"
#include "mobman/experiments/traction.hpp"
#include "mobman/io/number_table.hpp"

namespace {

using namespace mobman;

void tyre_forces(benchmark::State& state, const TyreModel& tyre) {
  Eigen::Vector4d kappa(0.01, 0.05, -0.2, 0.6), alpha(0.0, 0.02, -0.1, 0.3), fz(240.0, 250.0, 230.0, 260.0);
  for (auto _ : state) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int i = 0; i < 4; ++i) sum += tyre.forces(kappa(i), alpha(i), fz(i), 0.5);
    benchmark::DoNotOptimize(sum);
    benchmark::ClobberMemory();
  }
}
void BM_TyreForces4_Burckhardt(benchmark::State& s) { tyre_forces(s, TyreModel::burckhardt(TyreModel::road("dry_asphalt"))); }
void BM_TyreForces4_MagicFormula(benchmark::State& s) { tyre_forces(s, TyreModel::magic_formula({17.16, 1.401, 1.2005, 0.0})); }
void BM_TyreForces4_UniTire(benchmark::State& s) { tyre_forces(s, TyreModel::unitire({0.9, 30.0, 18.0, 12.0, 0.3})); }
BENCHMARK(BM_TyreForces4_Burckhardt);
BENCHMARK(BM_TyreForces4_MagicFormula);
BENCHMARK(BM_TyreForces4_UniTire);

// The floor of an exact Magic Formula: only its library calls per wheel (the slip angle's tan, the
// resultant slip's sqrt, atan and sin; TyreModel::forces), on the same four wheels.
void BM_MagicFormulaLibmCalls4(benchmark::State& state) {
  Eigen::Vector4d kappa(0.01, 0.05, -0.2, 0.6), alpha(0.0, 0.02, -0.1, 0.3);
  for (auto _ : state) {
    double sum = 0.0;
    for (int i = 0; i < 4; ++i) {
      const double sy = std::tan(alpha(i)), s = std::sqrt(kappa(i) * kappa(i) + sy * sy);
      sum += std::sin(1.401 * std::atan(17.16 * s));
    }
    benchmark::DoNotOptimize(sum);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_MagicFormulaLibmCalls4);

void BM_SplitMu100s(benchmark::State& state) {
  std::string u = MOBMAN_LWA3_URDF;
  const BaseParams vehicle = load_base_params(u.substr(0, u.find_last_of('/') + 1) + "rmp400.toml");
  SplitMuOptions o;
  o.simulation.duration = 100.0;
  o.simulation.dt = 1e-3;
  o.simulation.substeps = 4;
  o.plant.cog_height = 0.35;
  o.plant.wheel = {0.3, 0.05, 0.015, 1.2, 0.9, 0.6, 0.2, {}};
  o.plant.wheel.tyre.burckhardt = TyreModel::road("dry_asphalt");
  o.plant.road.phase_times = ParameterVector::Zero(1);
  o.plant.road.phase_scales = ParameterVector::Ones(1);
  o.plant.road.left_scale = 0.0427;
  o.plant.road.left_time = 50.0;
  o.plant.road.left_x_min = -std::numeric_limits<double>::infinity();
  o.plant.road.left_x_max = std::numeric_limits<double>::infinity();
  o.track = {1.0, 20.0, 1.0, 0.2};
  TractionBaseControlOptions& c = o.controller;
  c = {TractionControlKind::kMrac, 119.0, 0.5, 2.0, 1.0, 0.1, 50.0, {}, {2.056, 5.0}, 10.0};
  c.mrac = {20.0, 2.056, 0.2, 3.084, 0.05, 64.93, 1.5, ParameterVector(4), 0.0, 0.0};
  c.mrac.gamma << 20.0, 20.0, 2.0, 2.0;
  for (auto _ : state) benchmark::DoNotOptimize(run_split_mu(vehicle, o));
}
BENCHMARK(BM_SplitMu100s)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
