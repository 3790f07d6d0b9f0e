#include "mobman/sim/loop.hpp"

#include "mobman/sim/run.hpp"

#include <cmath>
#include <string>

#include "mobman/model/model_error.hpp"

namespace mobman::sim {

void SimulationOptions::check(const std::string& where) const {
  if (!(duration >= dt))
    throw ModelError(options::join(where, "duration") + ": must be >= dt = " + format_value(dt) + " s, got " +
                     format_value(duration));
}

const char* status_name(LoopStatus s) noexcept { return s == LoopStatus::kOk ? "ok" : "non_finite"; }

LoopSettings SimulationOptions::loop() const {
  LoopSettings s;
  s.dt = dt;
  s.steps = static_cast<int>(std::llround(duration / dt));
  s.substeps = substeps;
  s.integrator = integrator;
  return s;
}

}  // namespace mobman::sim
