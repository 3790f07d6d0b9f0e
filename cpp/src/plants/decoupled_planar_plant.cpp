#include "mobman/plants/decoupled_planar_plant.hpp"

#include <limits>

namespace mobman {

DecoupledPlanarPlant::DecoupledPlanarPlant(const PlanarPlantOptions& options)
    : options_(options),
      t_change_(options.payload ? options.payload->time : std::numeric_limits<double>::infinity()) {
  validate(options_, "plant");
}

void DecoupledPlanarPlant::channels(sim::Log& log) const {
  log.add({{"pose", 3}, {"velocity", 3}, {"input", 3}, {"mass", 1}, {"yaw_inertia", 1}});
}

void DecoupledPlanarPlant::record(sim::LogRow& row, const State& x, const Input& u, double t) const noexcept {
  row.put(x.head<3>(), x.tail<3>(), u, mass_at(t), yaw_inertia_at(t));
}

}  // namespace mobman
