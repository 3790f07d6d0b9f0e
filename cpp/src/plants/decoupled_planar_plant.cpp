#include "mobman/plants/decoupled_planar_plant.hpp"

#include <limits>

namespace mobman {

DecoupledPlanarPlant::DecoupledPlanarPlant(const PlanarPlantOptions& options)
    : options_(options),
      t_change_(options.payload ? options.payload->time : std::numeric_limits<double>::infinity()) {
  validate(options_, "plant");
}

void DecoupledPlanarPlant::channels(sim::Log& log) const {
  log.add("pose", 3);
  log.add("velocity", 3);
  log.add("input", 3);
  log.add("mass", 1);
  log.add("yaw_inertia", 1);
}

void DecoupledPlanarPlant::record(sim::LogRow& row, const State& x, const Input& u, double t) const noexcept {
  row.put(x.head<3>());
  row.put(x.tail<3>());
  row.put(u);
  row.put(mass_at(t));
  row.put(yaw_inertia_at(t));
}

}  // namespace mobman
