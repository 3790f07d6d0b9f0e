#pragma once
// An experiment is a plant, a controller and a reference run through the
// loop (sim/loop.hpp) and recorded (sim/recorder.hpp): run() and
// run_continuous() assemble them, so that neither C++ nor Python needs an
// entry point of its own per experiment. One result convention everywhere:
// the log and the loop's status; a run that diverges stops at the first
// non-finite state and says so (status kNonFinite, steps_done, t_end), it
// does not throw.
#include <Eigen/Core>
#include <string>

#include "mobman/control/interface.hpp"
#include "mobman/sim/closed_loop.hpp"
#include "mobman/sim/log.hpp"
#include "mobman/sim/loop.hpp"
#include "mobman/sim/recorder.hpp"

namespace mobman::sim {

struct RunResult {
  Log log;                      // rows 0 .. steps_done - 1 are written
  LoopStatus status = LoopStatus::kOk;
  StepCount steps_done = 0;     // samples recorded
  double t_end = 0.0;           // time reached [s]: t0 + steps_done dt (< t0 + steps dt when it stopped early)
  Eigen::VectorXd final_state;  // the state at t_end (the plant's, or [plant; controller])
  bool ok() const noexcept { return status == LoopStatus::kOk; }
};

// "ok" or "non_finite".
const char* status_name(LoopStatus s) noexcept;

namespace detail {
template <class LoopPlant, class Controller, class Reference>
RunResult run_recorded(const LoopPlant& plant, Controller& controller, const Reference& reference,
                       typename LoopPlant::State x, const LoopSettings& s) {
  validate(s, "simulation");
  RunResult res{Log(s.steps), LoopStatus::kOk, 0, s.t0, {}};
  Recorder<LoopPlant, Controller, Reference> rec(res.log, plant, controller, reference);
  const LoopResult loop = run_loop(plant, controller, reference, x, s, rec);
  res.status = loop.status;
  res.steps_done = loop.steps_done;
  res.t_end = s.t0 + static_cast<double>(loop.steps_done) * s.dt;
  res.final_state = x;
  return res;
}
}  // namespace detail

// A sampled controller driving `plant` from x0 along `reference`.
template <class Plant, class Controller, class Reference>
RunResult run(const Plant& plant, Controller& controller, const Reference& reference,
              const typename Plant::State& x0, const LoopSettings& s) {
  static_assert(is_plant<Plant>::value, "not a Plant (control/interface.hpp)");
  static_assert(is_reference<Reference>::value, "not a Reference (control/interface.hpp)");
  static_assert(is_controller_for<Controller, Plant, Reference>::value,
                "not a Controller of this plant and reference (control/interface.hpp)");
  return detail::run_recorded(plant, controller, reference, x0, s);
}

// A continuous-time controller integrated with `plant` (sim/closed_loop.hpp),
// from the plant state x0 and the controller state xc0.
template <class Plant, class Controller, class Reference>
RunResult run_continuous(const Plant& plant, const Controller& controller, const Reference& reference,
                         const typename Plant::State& x0, const typename Controller::State& xc0,
                         const LoopSettings& s) {
  static_assert(is_plant<Plant>::value, "not a Plant (control/interface.hpp)");
  static_assert(is_reference<Reference>::value, "not a Reference (control/interface.hpp)");
  static_assert(is_continuous_controller_for<Controller, Plant, Reference>::value,
                "not a ContinuousController of this plant and reference (control/interface.hpp)");
  using Loop = ClosedLoop<Plant, Controller, Reference>;
  const Loop loop(plant, controller, reference);
  ZeroInput<typename Plant::Input> none;
  return detail::run_recorded(loop, none, reference, Loop::state(x0, xc0), s);
}

}  // namespace mobman::sim
