// Arm computed-torque tracking (seed §3.2.7-3.2.8): 60 s of the closed loop at
// 1 kHz (ArmPlant forward dynamics with friction, RK4 or semi-implicit Euler,
// ComputedTorque or PdGravity, the precomputed joint reference, full logging).
// One iteration = 60 000 control steps; the goal is < 1 s per iteration.
// Also the reference construction (IK + augmented Jacobian per sample) and one
// controller step alone.
#include <benchmark/benchmark.h>

#include "mobman/io/urdf.hpp"
#include "mobman/model/model_scaling.hpp"
#include "mobman/experiments/arm_tracking.hpp"

namespace {

using namespace mobman;

const ArmModel& arm() {
  static const ArmModel m = with_friction_smoothing(load_urdf_file(MOBMAN_LWA3_URDF, "base_link", "flange"), 0.05);
  return m;
}

// data/arm_tracking.toml's default path.
CartesianPath path() {
  CartesianPath p;
  p.centre = {0.42, -0.1, 0.15};
  p.velocity = {0.0, 0.008, 0.0};
  p.amplitude = {0.1, 0.0, 0.1};
  p.phase = {0.0, 0.0, M_PI / 2};
  p.angular_frequency = 0.25;
  p.orientation = rotation_from_roll_pitch_yaw({0.0, M_PI, 0.0});
  return p;
}

JointReferenceOptions grid(int steps) {
  JointReferenceOptions o;
  o.steps = steps;
  o.initial_guess << 0.0, 0.5, 0.0, 1.2, 0.0, 1.2, 0.0;
  return o;
}

const JointReference& reference() {
  static FeasibilityReport rep;
  static const JointReference ref(arm(), path(), grid(60000), rep);
  return ref;
}

template <class Controller>
void closed_loop(benchmark::State& state, Controller ctl, sim::Integrator integrator) {
  const JointReference& ref = reference();
  sim::LoopSettings loop;
  loop.dt = 1e-3;  // the reference's grid (JointReferenceOptions::dt)
  loop.steps = 60000;
  loop.integrator = integrator;
  const ArmPlant plant(arm());
  sim::Log log(loop.steps);
  sim::Recorder<ArmPlant, Controller, JointReference> rec(log, plant, ctl, ref);
  for (auto _ : state) {
    ArmPlant::State x = ArmPlant::state(ref.sample(0).q, ref.sample(0).qd);
    const sim::LoopResult r = sim::run_loop(plant, ctl, ref, x, loop, rec);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(x);
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(loop.steps) * state.iterations(),
                                                     benchmark::Counter::kIsRate);
}

JointGains gains() { return JointGains::from_frequency(Vector7d::Constant(10.0), Vector7d::Constant(1.0)); }

void BM_Arm60s_ComputedTorque_RK4(benchmark::State& s) {
  closed_loop(s, ComputedTorque(arm(), gains()), sim::Integrator::kRk4);
}
void BM_Arm60s_ComputedTorque_SemiImplicitEuler(benchmark::State& s) {
  closed_loop(s, ComputedTorque(arm(), gains()), sim::Integrator::kSemiImplicitEuler);
}
void BM_Arm60s_PdGravity_RK4(benchmark::State& s) {
  closed_loop(s, PdGravity(arm(), gains(), reference().sample(0).q), sim::Integrator::kRk4);
}

void BM_ArmReference60s(benchmark::State& state) {
  for (auto _ : state) {
    FeasibilityReport rep;
    const JointReference ref(arm(), path(), grid(60000), rep);
    benchmark::DoNotOptimize(ref.q().data());
  }
}

void BM_ComputedTorqueStep(benchmark::State& state) {
  ComputedTorque ctl(arm(), gains());
  const ArmReferenceSample r = reference().sample(1.0);
  const ArmMeasurement y{r.q, r.qd};
  for (auto _ : state) benchmark::DoNotOptimize(ctl.step(y, r, 1.0));
}

}  // namespace

BENCHMARK(BM_Arm60s_ComputedTorque_RK4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Arm60s_ComputedTorque_SemiImplicitEuler)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Arm60s_PdGravity_RK4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ArmReference60s)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ComputedTorqueStep);
BENCHMARK_MAIN();
