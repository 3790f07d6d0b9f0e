#include "mobman/plants/decoupled_planar_plant.hpp"

#include <cmath>
#include <string>

#include "mobman/model/model_error.hpp"

namespace mobman {

DecoupledPlanarPlant::DecoupledPlanarPlant(PlanarInertia before, PlanarInertia after, double t_change)
    : before_(before), after_(after), t_change_(t_change) {
  for (const auto& [name, v] : {std::pair<const char*, double>{"mass", before.mass}, {"yaw_inertia", before.yaw_inertia},
                                {"payload.mass", after.mass}, {"payload.yaw_inertia", after.yaw_inertia}})
    if (!(v > 0.0) || !std::isfinite(v))
      throw ModelError(std::string(name) + ": must be finite and > 0, got " + std::to_string(v));
  if (std::isnan(t_change)) throw ModelError("payload.time: must not be NaN");
}

}  // namespace mobman
