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

}  // namespace mobman
