#include "mobman/sim/loop.hpp"

#include <cmath>
#include <string>

#include "mobman/model/model_error.hpp"

namespace mobman::sim {

void validate(const LoopSettings& s) {
  if (!(s.dt > 0 && std::isfinite(s.dt))) throw ModelError("simulation.dt: must be > 0, got " + std::to_string(s.dt));
  if (s.steps < 1) throw ModelError("simulation.steps: must be >= 1, got " + std::to_string(s.steps));
  if (s.substeps < 1) throw ModelError("simulation.substeps: must be >= 1, got " + std::to_string(s.substeps));
  if (!std::isfinite(s.t0)) throw ModelError("simulation.t0: must be finite");
}

}  // namespace mobman::sim
