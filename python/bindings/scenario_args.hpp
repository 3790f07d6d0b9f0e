#pragma once
// Arguments of the scenario bindings: dicts of numbers from the TOML
// configurations (errors name "<where>.<key>"), base trajectories from a
// dict, and simulation logs as dicts of numpy arrays.
#include <initializer_list>
#include <string>

#include "arrays.hpp"
#include "mobman/references/base_trajectory.hpp"
#include "mobman/sim/log.hpp"
#include "mobman/sim/loop.hpp"

namespace mobman::py_bind {

void refuse_unknown(const py::dict& d, std::initializer_list<const char*> known, const std::string& where);
py::handle require(const py::dict& d, const char* key, const std::string& where);
double number(const py::dict& d, const char* key, const std::string& where);
bool boolean(const py::dict& d, const char* key, const std::string& where);
Eigen::Vector2d vec2(py::handle v, const std::string& name);

template <int N>
Eigen::Matrix<double, N, 1> vecN(py::handle v, const std::string& name) {
  const Batch b = as_batch(v, name.c_str(), {N});
  if (!b.batch_shape.empty()) throw py::value_error(name + ": expected " + std::to_string(N) + " numbers");
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(b.array.data());
}

// line, circle, figure_eight, sine or waypoints (keys: see docs/base.md).
BaseTrajectory reference_from_dict(const py::dict& d, double x_icr);

// Loop settings for `duration` [s] at period `dt` [s]; ValueError naming
// simulation.dt / simulation.duration / simulation.substeps otherwise.
sim::LoopSettings loop_settings(double duration, double dt, int substeps = 1);

// The first `rows` samples of every channel: name -> (rows,) or (rows, width).
py::dict log_to_dict(const sim::Log& log, py::ssize_t rows);

}  // namespace mobman::py_bind
