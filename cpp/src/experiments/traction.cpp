#include "mobman/experiments/traction.hpp"

namespace mobman {

sim::RunResult run_single_wheel(const SingleWheelOptions& o) {
  validate(o, "");
  const sim::LoopSettings loop = o.simulation.loop("simulation");
  const QuarterVehiclePlant plant(o.plant);
  WheelController controller(o.controller, o.plant.wheel_radius, o.plant.wheel.slip_floor, loop.dt);
  const WheelReference reference(o.reference);
  return sim::run(plant, controller, reference, QuarterVehiclePlant::State::Zero(), loop);
}

sim::RunResult run_split_mu(const BaseParams& vehicle, const SplitMuOptions& o) {
  validate(o, "");
  const sim::LoopSettings loop = o.simulation.loop("simulation");
  const TractionBasePlant plant(vehicle, o.plant, o.track);
  TractionBaseController controller(vehicle, o.controller, o.plant.wheel, loop.dt);
  const Track track(o.track);
  return sim::run(plant, controller, track, plant.rolling(0.0, 0.0, 0.0, o.track.speed), loop);
}

}  // namespace mobman
