#pragma once
// Arguments of the seed's MRAC scenarios shared by bind_mrac.cpp (indirect
// form) and bind_direct_mrac.cpp (direct form): the plant dict ([plant] of
// data/mrac.toml, with the optional payload keys) and the run settings.
#include <pybind11/pybind11.h>

#include "mobman/plants/decoupled_planar_plant.hpp"
#include "mobman/experiments/planar_mrac.hpp"

namespace mobman::py_bind {
namespace py = pybind11;

// keys mass, yaw_inertia [, payload_time, payload_mass, payload_yaw_inertia].
DecoupledPlanarPlant plant_from_dict(const py::dict& d);
// Loop settings (validated) and the initial pose / velocity (3,) [m, m, rad] and [m/s, m/s, rad/s].
sim::PlanarMracSettings planar_mrac_settings(double duration, double dt, int substeps, py::handle initial_pose,
                                             py::handle initial_velocity);

}  // namespace mobman::py_bind
