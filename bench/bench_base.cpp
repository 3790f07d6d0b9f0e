// Mobile base: 100 s of the full closed loop at 1 kHz (kinematic tracking +
// velocity controller + current loop + free-body friction plant with the
// electrical drive), the seed's sine trajectory. One iteration = 100 000 steps.
#include <benchmark/benchmark.h>

#include "mobman/io/number_table.hpp"
#include "mobman/experiments/base_tracking.hpp"

namespace {

using namespace mobman;

const BaseParams& rmp400() {
  static const BaseParams p = [] {
    std::string u = MOBMAN_LWA3_URDF;
    return load_base_params(u.substr(0, u.find_last_of('/') + 1) + "rmp400.toml");
  }();
  return p;
}

template <class Plant>
void closed_loop(benchmark::State& state, sim::Integrator integrator) {
  const BaseParams& p = rmp400();
  const BaseTrajectory ref = BaseTrajectory::sine({0, 0}, 0.1, 1.0, 1.0);
  const KinematicTrackingGains kg{2.0, 50.0, 10.0};
  const VelocityControllerGains vg{20.0, 100.0, 300.0, true};
  sim::LoopSettings loop;
  loop.dt = 1e-3;
  loop.steps = 100000;
  loop.integrator = integrator;
  const Plant plant(p);
  sim::Log log(loop.steps);
  PiBaseTracking ctl(p, kg, vg, loop.dt);
  sim::Recorder<Plant, PiBaseTracking, BaseTrajectory> rec(log, plant, ctl, ref);
  for (auto _ : state) {
    ctl.reset();
    typename Plant::State x = Plant::state({0.0, -0.2, 0.0});
    const sim::LoopResult r = sim::run_loop(plant, ctl, ref, x, loop, rec);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(x);
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(loop.steps) * state.iterations(),
                                                     benchmark::Counter::kIsRate);
}

void BM_Base100s_FreeBody_RK4(benchmark::State& s) { closed_loop<FreeBodyPlant>(s, sim::Integrator::kRk4); }
void BM_Base100s_FreeBody_SemiImplicitEuler(benchmark::State& s) {
  closed_loop<FreeBodyPlant>(s, sim::Integrator::kSemiImplicitEuler);
}
void BM_Base100s_Constrained_RK4(benchmark::State& s) { closed_loop<ConstrainedPlant>(s, sim::Integrator::kRk4); }

// One control step alone (kinematic law + velocity controller + current loop).
void BM_BaseControllerStep(benchmark::State& state) {
  const BaseParams& p = rmp400();
  const BaseTrajectory ref = BaseTrajectory::figure_eight({0, 0}, 2.0, 60.0);
  PiBaseTracking ctl(p, KinematicTrackingGains{2.0, 50.0, 10.0}, VelocityControllerGains{20.0, 100.0, 300.0, true},
                     1e-3);
  const FreeBodyPlant plant(p);
  const BaseMeasurement m = plant.measure(FreeBodyPlant::state({0.1, 0.1, 0.3}, {0.3, 0.0, 0.1}));
  const BaseReferenceSample r = ref.sample(3.0);
  for (auto _ : state) benchmark::DoNotOptimize(ctl.step(m, r, 3.0));
}

}  // namespace

BENCHMARK(BM_Base100s_FreeBody_RK4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Base100s_FreeBody_SemiImplicitEuler)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Base100s_Constrained_RK4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BaseControllerStep);
BENCHMARK_MAIN();
