#include "mobman/sim/loop.hpp"

#include "mobman/sim/run.hpp"

#include <cmath>
#include <string>

#include "mobman/model/model_error.hpp"

namespace mobman::sim {

namespace {

// A count as an integer while it is one (up to 2^53), else as a double.
std::string count_text(double n) {
  return n < 9007199254740992.0 ? std::to_string(static_cast<long long>(n)) : format_value(n);
}

}  // namespace

StepCount step_count(double duration, double dt, const std::string& where) {
  const std::string key = options::join(where, "duration");
  if (!(std::isfinite(dt) && dt > 0))
    options::refuse(options::join(where, "dt"), "must be > 0, got " + format_value(dt));
  if (!(std::isfinite(duration) && duration >= dt))
    options::refuse(key, "must be >= dt = " + format_value(dt) + " s, got " + format_value(duration));
  // In double, before any conversion to an integer: a count past the cap is refused, never wrapped.
  const double n = std::round(duration / dt);
  if (!(n <= static_cast<double>(kMaxSteps)))
    options::refuse(key, "duration / dt = " + format_value(duration) + " s / " + format_value(dt) + " s = " +
                             count_text(n) + " control periods, more than the cap of " + std::to_string(kMaxSteps) +
                             " (sim::kMaxSteps); shorten duration or lengthen dt");
  return static_cast<StepCount>(n);
}

void SimulationOptions::check(const std::string& where) const { step_count(duration, dt, where); }

const char* status_name(LoopStatus s) noexcept { return s == LoopStatus::kOk ? "ok" : "non_finite"; }

LoopSettings SimulationOptions::loop(const std::string& where) const {
  LoopSettings s;
  s.dt = dt;
  s.steps = step_count(duration, dt, where);
  s.substeps = substeps;
  s.integrator = integrator;
  return s;
}

}  // namespace mobman::sim
