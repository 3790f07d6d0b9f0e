#pragma once
// The one fixed-rate simulation loop (DESIGN.md, "Simulation and scenarios:
// one mechanism each"). Every experiment -- the base's tracking, the arm's
// computed torque, MRAC -- is a configuration of run_loop with its own
// plant, controller, reference and recorder. Everything it calls must be
// real-time safe: noexcept, no allocation, no I/O.
//
// Concepts (C++17: checked by use, documented here):
//
//   Plant
//     using State       = Eigen::Matrix<double, N, 1>;   fixed size
//     using Input       = a fixed-size Eigen vector (actuator commands)
//     using Measurement = what the controller sees
//     static constexpr int kPositions;   leading entries of State integrated
//                                        from the others (semi-implicit Euler)
//     State derivative(const State& x, const Input& u, double t) const noexcept;
//     Measurement measure(const State& x) const noexcept;
//
//   Controller
//     Input step(const Measurement& y, const Reference::Sample& r, double t) noexcept;
//     (may keep internal state: integrators, filters, estimates)
//
//   Reference
//     Sample sample(double t) const noexcept;   desired state and derivatives
//                                               (analytic, not differenced)
//
//   Recorder (callable)
//     void operator()(int k, double t, const State& x, const Measurement& y,
//                     const Sample& r, const Input& u) noexcept;
//     writes sample k into preallocated storage (sim/log.hpp).
//
//   Optional, on the Plant:
//     State constrain(const State& x) const noexcept;
//     applied after every integration step: keeps states that live in a set
//     (projected adaptive estimates, see sim/closed_loop.hpp) inside it.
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
#include <type_traits>
#include <utility>

#include "mobman/sim/integrators.hpp"

namespace mobman::sim {

namespace detail {
template <class P, class = void>
struct has_constrain : std::false_type {};
template <class P>
struct has_constrain<P, std::void_t<decltype(std::declval<const P&>().constrain(std::declval<const typename P::State&>()))>>
    : std::true_type {};
}  // namespace detail

struct LoopSettings {
  double dt = 1e-3;   // control period [s]
  int steps = 0;      // number of control periods
  int substeps = 1;   // integration steps per control period
  Integrator integrator = Integrator::kRk4;
  double t0 = 0.0;
};

// Configuration-time check of the settings (ModelError naming simulation.dt,
// simulation.steps, simulation.substeps or simulation.t0).
void validate(const LoopSettings& s);

enum class LoopStatus { kOk, kNonFinite };

struct LoopResult {
  LoopStatus status = LoopStatus::kOk;
  int steps_done = 0;  // samples recorded; < steps when the state became non-finite
};

template <class Plant, class Controller, class Reference, class Recorder>
LoopResult run_loop(const Plant& plant, Controller& controller, const Reference& reference,
                    typename Plant::State& x, const LoopSettings& s, Recorder&& record) noexcept {
  using State = typename Plant::State;
  const double h = s.dt / s.substeps;
  LoopResult res;
  for (int k = 0; k < s.steps; ++k) {
    const double t = s.t0 + k * s.dt;
    const auto y = plant.measure(x);
    const auto r = reference.sample(t);
    const auto u = controller.step(y, r, t);
    record(k, t, x, y, r, u);
    res.steps_done = k + 1;
    const auto f = [&](const State& xs, double ts) noexcept { return plant.derivative(xs, u, ts); };
    for (int j = 0; j < s.substeps; ++j) {
      x = integrate_step<Plant::kPositions>(s.integrator, f, x, t + j * h, h);
      if constexpr (detail::has_constrain<Plant>::value) x = plant.constrain(x);
    }
    if (!x.allFinite()) {
      res.status = LoopStatus::kNonFinite;
      return res;
    }
  }
  return res;
}

}  // namespace mobman::sim
