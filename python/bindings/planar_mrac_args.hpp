#pragma once
// The plant dict of the seed's MRAC scenarios ([plant] of data/mrac.toml, with
// the optional payload keys), shared by bind_mrac.cpp (indirect form) and
// bind_direct_mrac.cpp (direct form).
#include <pybind11/pybind11.h>

#include "mobman/base/decoupled_planar_plant.hpp"

namespace mobman::py_bind {
namespace py = pybind11;

// keys mass, yaw_inertia [, payload_time, payload_mass, payload_yaw_inertia].
DecoupledPlanarPlant plant_from_dict(const py::dict& d);

}  // namespace mobman::py_bind
