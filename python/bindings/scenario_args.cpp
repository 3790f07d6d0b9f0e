#include "scenario_args.hpp"

#include <algorithm>
#include <cmath>

namespace mobman::py_bind {

void refuse_unknown(const py::dict& d, std::initializer_list<const char*> known, const std::string& where) {
  for (const auto& [k, _] : d) {
    const std::string key = py::str(k);
    bool ok = false;
    std::string allowed;
    for (const char* kn : known) ok = ok || key == kn, allowed += (allowed.empty() ? "" : ", ") + std::string(kn);
    if (!ok) throw py::value_error(where + "." + key + ": unknown key; allowed: " + allowed);
  }
}

py::handle require(const py::dict& d, const char* key, const std::string& where) {
  if (!d.contains(key)) throw py::value_error(where + "." + key + ": missing");
  return d[key];
}

double number(const py::dict& d, const char* key, const std::string& where) {
  const py::handle v = require(d, key, where);
  if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)))
    throw py::value_error(where + "." + key + ": expected a number, got " + py::repr(v).cast<std::string>());
  return v.cast<double>();
}

bool boolean(const py::dict& d, const char* key, const std::string& where) {
  const py::handle v = require(d, key, where);
  if (!py::isinstance<py::bool_>(v)) throw py::value_error(where + "." + key + ": expected true or false");
  return v.cast<bool>();
}

Eigen::Vector2d vec2(py::handle v, const std::string& name) {
  const Batch b = as_batch(v, name.c_str(), {2});
  if (!b.batch_shape.empty()) throw py::value_error(name + ": expected 2 numbers");
  return {b.array.data()[0], b.array.data()[1]};
}

BaseTrajectory reference_from_dict(const py::dict& d, double x_icr) {
  const std::string w = "reference";
  const py::handle kind_h = require(d, "type", w);
  if (!py::isinstance<py::str>(kind_h)) throw py::value_error("reference.type: expected a string");
  const std::string kind = kind_h.cast<std::string>();
  BaseTrajectory r = [&] {
    if (kind == "line") {
      refuse_unknown(d, {"type", "start", "heading", "speed"}, w);
      return BaseTrajectory::line(vec2(require(d, "start", w), "reference.start"), number(d, "heading", w),
                                  number(d, "speed", w));
    }
    if (kind == "circle") {
      refuse_unknown(d, {"type", "centre", "radius", "speed", "phase", "ccw"}, w);
      return BaseTrajectory::circle(vec2(require(d, "centre", w), "reference.centre"), number(d, "radius", w),
                                    number(d, "speed", w), number(d, "phase", w), boolean(d, "ccw", w));
    }
    if (kind == "figure_eight") {
      refuse_unknown(d, {"type", "centre", "amplitude", "period"}, w);
      return BaseTrajectory::figure_eight(vec2(require(d, "centre", w), "reference.centre"),
                                          number(d, "amplitude", w), number(d, "period", w));
    }
    if (kind == "sine") {
      refuse_unknown(d, {"type", "start", "speed", "amplitude", "wavenumber"}, w);
      return BaseTrajectory::sine(vec2(require(d, "start", w), "reference.start"), number(d, "speed", w),
                                  number(d, "amplitude", w), number(d, "wavenumber", w));
    }
    if (kind == "waypoints") {
      refuse_unknown(d, {"type", "t", "points", "start_velocity", "end_velocity", "min_speed"}, w);
      const Batch t = as_batch(require(d, "t", w), "reference.t", {});
      const Batch p = as_batch(require(d, "points", w), "reference.points", {2});
      if (t.batch_shape.size() != 1) throw py::value_error("reference.t: expected a list of times");
      if (p.batch_shape.size() != 1) throw py::value_error("reference.points: expected a list of [x, y]");
      std::vector<double> tv(t.array.data(), t.array.data() + t.count);
      std::vector<Eigen::Vector2d> pv;
      for (py::ssize_t i = 0; i < p.count; ++i) pv.emplace_back(p.item(i, 2)[0], p.item(i, 2)[1]);
      return BaseTrajectory::waypoints(tv, pv, vec2(require(d, "start_velocity", w), "reference.start_velocity"),
                                       vec2(require(d, "end_velocity", w), "reference.end_velocity"),
                                       number(d, "min_speed", w));
    }
    throw py::value_error("reference.type: unknown '" + kind +
                          "'; allowed: line, circle, figure_eight, sine, waypoints");
  }();
  r.with_x_icr(x_icr);
  return r;
}

sim::LoopSettings loop_settings(double duration, double dt, int substeps) {
  if (!(dt > 0 && std::isfinite(dt))) throw py::value_error("simulation.dt: must be > 0 s, got " + std::to_string(dt));
  if (!(duration >= dt && std::isfinite(duration)))
    throw py::value_error("simulation.duration: must be >= dt, got " + std::to_string(duration));
  if (substeps < 1 || substeps > 1000)
    throw py::value_error("simulation.substeps: must be an integer in [1, 1000], got " + std::to_string(substeps));
  sim::LoopSettings s;
  s.dt = dt;
  s.steps = static_cast<int>(std::llround(duration / dt));
  s.substeps = substeps;
  return s;
}

py::dict log_to_dict(const sim::Log& log, py::ssize_t rows) {
  py::dict out;
  for (const sim::Log::Channel& c : log.channels()) {
    Array a = c.width == 1 ? Array(std::vector<py::ssize_t>{rows}) : Array(std::vector<py::ssize_t>{rows, c.width});
    std::copy(c.data.begin(), c.data.begin() + rows * c.width, a.mutable_data());
    out[c.name.c_str()] = a;
  }
  return out;
}

}  // namespace mobman::py_bind
