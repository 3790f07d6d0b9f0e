#pragma once
// The one fixed-rate simulation loop. Every experiment -- the base's
// tracking, the arm's computed torque, MRAC -- runs a plant, a controller and
// a reference of the concepts of control/interface.hpp through run_loop, and
// a recorder writes each sample into a preallocated log (sim/recorder.hpp,
// sim/run.hpp). Everything it calls is real-time safe: noexcept, no
// allocation, no I/O.
//
//   Recorder (callable)
//     void operator()(StepCount k, double t, const State& x, const Measurement& y,
//                     const Sample& r, const Input& u) noexcept;
//
// A continuous-time controller (filters and estimates integrated with the
// plant, as the seed's MRAC is) runs through the same loop: see
// sim/closed_loop.hpp, which makes the pair one Plant.
//
// Timing: at t_k = t0 + k dt (k = 0 .. steps-1) the loop measures, samples the
// reference, calls the controller, records, then integrates the plant over
// [t_k, t_k + dt] with the input held (zero-order hold, as a digital
// controller does) in `substeps` equal steps of the chosen integrator.
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>

#include "mobman/control/interface.hpp"
#include "mobman/options.hpp"
#include "mobman/sim/integrators.hpp"
#include "mobman/sim/log.hpp"

namespace mobman::sim {

// The most control periods one run may have. Every run preallocates its log
// (one row of all channels per period: ~40 doubles for the base, ~60 for the
// arm) and an arm run its joint reference (24 doubles per period): 10^7
// periods are 3-7 GB, ~2.8 h at the shipped 1 ms period and 100x the longest
// shipped run (base tracking, 100 s). Longer is far more often a unit
// mistake (ms for s) than a wish, and would not fit a workstation anyway.
inline constexpr StepCount kMaxSteps = 10'000'000;

// The allowed step counts: 1 .. kMaxSteps.
inline options::Domain step_domain() { return options::between(1, static_cast<double>(kMaxSteps)); }

// round(duration / dt), computed without narrowing. Throws ModelError naming
// where.duration and dt when duration < dt or either is not finite and > 0,
// and naming duration, dt and the cap when there are more than kMaxSteps.
StepCount step_count(double duration, double dt, const std::string& where);

// The loop's time grid and integration.
struct LoopSettings {
  double dt = kUnset;  // control period [s]
  StepCount steps = 0; // number of control periods
  int substeps = 1;    // integration steps per control period
  Integrator integrator = Integrator::kRk4;
  double t0 = 0.0;     // time of the first sample [s]
  static auto fields() {
    using S = LoopSettings;
    using namespace options;
    return std::make_tuple(
        option("dt", &S::dt, positive(), "control period [s]"),
        option("steps", &S::steps, step_domain(), "number of control periods"),
        with_default(option("substeps", &S::substeps, between(1, 1000), "integration steps per control period"), 1),
        with_default(option("integrator", &S::integrator, "integration method"), Integrator::kRk4),
        with_default(option("t0", &S::t0, finite(), "time of the first sample [s]"), 0.0));
  }
};

// A run of `duration` seconds, as the data files give it.
struct SimulationOptions {
  double duration = kUnset;  // [s]
  double dt = kUnset;        // control period [s]
  int substeps = 1;
  Integrator integrator = Integrator::kRk4;
  static auto fields() {
    using S = SimulationOptions;
    using namespace options;
    return std::make_tuple(
        option("duration", &S::duration, positive(), "simulated time [s]"),
        option("dt", &S::dt, positive(), "control period [s]"),
        with_default(option("substeps", &S::substeps, between(1, 1000), "integration steps per control period"), 1),
        with_default(option("integrator", &S::integrator, "integration method"), Integrator::kRk4));
  }
  // The step count's rules (step_count).
  void check(const std::string& where) const;
  // round(duration / dt) periods from t = 0; `where` names the keys in its errors.
  LoopSettings loop(const std::string& where = "") const;
};

enum class LoopStatus { kOk, kNonFinite };

struct LoopResult {
  LoopStatus status = LoopStatus::kOk;
  StepCount steps_done = 0;  // samples recorded; < steps when the state became non-finite
};

template <class Plant, class Controller, class Reference, class Recorder>
LoopResult run_loop(const Plant& plant, Controller& controller, const Reference& reference,
                    typename Plant::State& x, const LoopSettings& s, Recorder&& record) noexcept {
  using State = typename Plant::State;
  const double h = s.dt / s.substeps;
  LoopResult res;
  for (StepCount k = 0; k < s.steps; ++k) {
    const double t = s.t0 + static_cast<double>(k) * s.dt;
    const auto y = plant.measure(x);
    const auto r = reference.sample(t);
    const auto u = controller.step(y, r, t);
    record(k, t, x, y, r, u);
    res.steps_done = k + 1;
    const auto f = [&](const State& xs, double ts) noexcept { return plant.derivative(xs, u, ts); };
    for (int j = 0; j < s.substeps; ++j) {
      x = integrate_step<Plant::kPositions>(s.integrator, f, x, t + j * h, h);
      if constexpr (has_constrain<Plant>::value) x = plant.constrain(x);
    }
    if (!x.allFinite()) {
      res.status = LoopStatus::kNonFinite;
      return res;
    }
  }
  return res;
}

}  // namespace mobman::sim
