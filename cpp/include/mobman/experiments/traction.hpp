#pragma once
// The traction experiments (python/mobman/scenarios/traction.py,
// docs/traction.md): one wheel tracking a speed (or slip) reference over a
// road whose friction changes, under the direct MRAC, the frozen law or the
// PI; and the four-wheel base on the split-mu track.
#include "mobman/control/traction/traction_base_controller.hpp"
#include "mobman/control/traction/wheel_control.hpp"
#include "mobman/model/base_params.hpp"
#include "mobman/plants/traction_base_plant.hpp"
#include "mobman/references/track.hpp"
#include "mobman/options.hpp"
#include "mobman/plants/wheel_plant.hpp"
#include "mobman/sim/run.hpp"

namespace mobman {

struct SingleWheelOptions {
  sim::SimulationOptions simulation;
  QuarterVehicleOptions plant;
  WheelControlOptions controller;
  WheelReferenceOptions reference;
  static auto fields() {
    using S = SingleWheelOptions;
    using namespace options;
    return std::make_tuple(option("simulation", &S::simulation, "duration, dt, substeps"),
                           option("plant", &S::plant, "the quarter vehicle"),
                           option("controller", &S::controller, "the wheel's controller"),
                           option("reference", &S::reference, "the wheel's speed or slip reference"));
  }
};

// From rest ([x, v, omega] = 0).
sim::RunResult run_single_wheel(const SingleWheelOptions& options);

// The seed's 4WD case: the base on the track, the left side's friction
// dropping at road.left_time.
struct SplitMuOptions {
  sim::SimulationOptions simulation;
  TractionBaseOptions plant;
  TrackOptions track;
  TractionBaseControlOptions controller;
  static auto fields() {
    using S = SplitMuOptions;
    using namespace options;
    return std::make_tuple(option("simulation", &S::simulation, "duration, dt, substeps"),
                           option("plant", &S::plant, "the base's wheels, tyres, COG height and road"),
                           option("track", &S::track, "the track (reference and the road's centre line)"),
                           option("controller", &S::controller, "the traction controller"));
  }
};

// From the track's start, rolling at the track's speed. `vehicle`: the base (data/rmp400.toml).
sim::RunResult run_split_mu(const BaseParams& vehicle, const SplitMuOptions& options);

}  // namespace mobman
