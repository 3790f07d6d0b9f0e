#pragma once
// The one recorder of the loop (sim/loop.hpp): it logs the time and whatever
// the run's components declare (channels() and record(), control/interface.hpp),
// so that an experiment is its plant, controller and reference, and a new
// component brings its own signals. Channels are added at construction
// (configuration time, allocates); the call in the loop only writes.
#include "mobman/control/interface.hpp"
#include "mobman/sim/log.hpp"

namespace mobman::sim {

template <class Plant, class Controller, class Reference>
class Recorder {
 public:
  // Adds "t" and the components' channels to `log` (after any it has).
  Recorder(Log& log, const Plant& plant, const Controller& controller, const Reference& reference)
      : log_(log), plant_(plant), controller_(controller), reference_(reference) {
    first_ = log.add("t", 1);
    if constexpr (has_channels<Plant>::value) plant.channels(log);
    if constexpr (has_channels<Reference>::value) reference.channels(log);
    if constexpr (has_channels<Controller>::value) controller.channels(log);
  }

  void operator()(StepCount k, double t, const typename Plant::State& x, const typename Plant::Measurement& /*y*/,
                  const typename Reference::Sample& r, const typename Plant::Input& u) noexcept {
    LogRow row(log_, k, first_);
    row.put(t);
    if constexpr (has_channels<Plant>::value) plant_.record(row, x, u, t);
    if constexpr (has_channels<Reference>::value) reference_.record(row, r);
    if constexpr (has_channels<Controller>::value) controller_.record(row);
  }

 private:
  Log& log_;
  const Plant& plant_;
  const Controller& controller_;
  const Reference& reference_;
  int first_ = 0;
};

}  // namespace mobman::sim
