// mobman._core.sim: the loop's settings, the result of a run, and run():
// any plant, controller and reference of experiments/components.hpp put
// together from Python, without an entry point of their own.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>
#include <string>

#include "expose.hpp"
#include "mobman/experiments/components.hpp"
#include "options.hpp"

namespace mobman::py_bind {

py::dict log_to_dict(const sim::Log& log, py::ssize_t rows) {
  py::dict out;
  for (const sim::Log::Channel& c : log.channels()) {
    Array a = c.width == 1 ? Array(std::vector<py::ssize_t>{rows}) : Array(std::vector<py::ssize_t>{rows, c.width});
    std::copy(c.data.begin(), c.data.begin() + rows * c.width, a.mutable_data());
    out[c.name.c_str()] = a;
  }
  return out;
}

namespace {

std::string type_name(py::handle obj) { return py::str(py::type::handle_of(obj).attr("__name__")); }

// f(obj.cast<T&>()) for the first T of the list that obj is; false if none.
template <class... T, class F>
bool visit(std::tuple<T...>*, py::handle obj, F&& f) {
  return ((py::isinstance<T>(obj) ? (f(obj.cast<T&>()), true) : false) || ...);
}

template <class Plant>
typename Plant::State initial_state(py::handle x0) {
  constexpr int n = Plant::State::RowsAtCompileTime;
  return vecN<n>(x0, "initial_state");
}

template <class Plant, class Reference>
sim::RunResult run_on(const Plant& plant, const Reference& reference, py::handle controller, py::handle x0,
                      const sim::LoopSettings& loop, py::handle plant_obj, py::handle reference_obj) {
  std::optional<sim::RunResult> result;
  const auto sampled = [&](auto& c) {
    using C = std::decay_t<decltype(c)>;
    if constexpr (is_controller_for<C, Plant, Reference>::value) {
      const typename Plant::State x = initial_state<Plant>(x0);
      py::gil_scoped_release release;
      result = sim::run(plant, c, reference, x, loop);
    }
  };
  const auto continuous = [&](auto& c) {
    using C = std::decay_t<decltype(c)>;
    if constexpr (is_continuous_controller_for<C, Plant, Reference>::value) {
      const typename Plant::State x = initial_state<Plant>(x0);
      py::gil_scoped_release release;
      result = sim::run_continuous(plant, c, reference, x, c.initial_state(), loop);
    }
  };
  const bool known = visit(static_cast<components::Controllers*>(nullptr), controller, sampled) ||
                     visit(static_cast<components::ContinuousControllers*>(nullptr), controller, continuous);
  if (!known) throw py::type_error("controller: " + type_name(controller) + " is not a controller of mobman");
  if (!result)
    throw py::type_error("controller: " + type_name(controller) + " cannot drive a " + type_name(plant_obj) +
                         " along a " + type_name(reference_obj));
  return std::move(*result);
}

sim::RunResult run(py::handle plant, py::handle controller, py::handle reference, py::handle x0,
                   const sim::LoopSettings& loop) {
  validate(loop, "loop");
  std::optional<sim::RunResult> result;
  const bool plant_known = visit(static_cast<components::Plants*>(nullptr), plant, [&](auto& p) {
    const bool reference_known = visit(static_cast<components::References*>(nullptr), reference, [&](auto& r) {
      result = run_on(p, r, controller, x0, loop, plant, reference);
    });
    if (!reference_known) throw py::type_error("reference: " + type_name(reference) + " is not a reference of mobman");
  });
  if (!plant_known) throw py::type_error("plant: " + type_name(plant) + " is not a plant of mobman");
  return std::move(*result);
}

}  // namespace

void expose_sim(py::module_& m) {
  m.attr("MAX_STEPS") = sim::kMaxSteps;
  bind_options<sim::LoopSettings>(m, "LoopSettings", "The loop's time grid and integration (sim/loop.hpp).")
      .def_static(
          "for_duration",
          [](const RealArg& duration, const RealArg& dt, int substeps, const std::string& integrator) {
            py::dict d;
            d["duration"] = real(duration, "duration"), d["dt"] = real(dt, "dt"), d["substeps"] = substeps,
            d["integrator"] = integrator;
            return detail::from_dict<sim::SimulationOptions>(d, "").loop();  // errors name the arguments
          },
          py::arg("duration"), py::arg("dt"), py::arg("substeps") = 1, py::arg("integrator") = "rk4",
          "round(duration / dt) periods of dt from t = 0.");
  bind_options<sim::SimulationOptions>(m, "SimulationOptions", "A run of `duration` seconds at period dt.")
      .def(
          "loop", [](const sim::SimulationOptions& s) { return s.loop(); },
          "The loop settings: round(duration / dt) periods from t = 0 (at most sim.MAX_STEPS).");
  py::class_<sim::RunResult>(m, "RunResult",
                             "The result of a run: its log (one row per control period), its status ('ok', or "
                             "'non_finite' when the state diverged and the run stopped early), the samples recorded, "
                             "the time reached (t_end) and the final state.")
      .def_property_readonly(
          "log", [](const sim::RunResult& r) { return log_to_dict(r.log, r.steps_done); },
          "dict: channel name -> array (steps_done,) or (steps_done, width); 't' is the sample time [s].")
      .def_property_readonly("status", [](const sim::RunResult& r) { return std::string(sim::status_name(r.status)); })
      .def_property_readonly("ok", &sim::RunResult::ok)
      .def_readonly("steps_done", &sim::RunResult::steps_done)
      .def_readonly("t_end", &sim::RunResult::t_end,
                    "Time reached [s]: t0 + steps_done dt, short of the loop's end when the run stopped early.")
      .def_readonly("final_state", &sim::RunResult::final_state)
      .def_property_readonly("channels", [](const sim::RunResult& r) {
        std::vector<std::string> names;
        for (const auto& c : r.log.channels()) names.push_back(c.name);
        return names;
      });
  m.def("run", &run, py::arg("plant"), py::arg("controller"), py::arg("reference"), py::arg("initial_state"),
        py::arg("loop"),
        "Runs `controller` on `plant` along `reference` from `initial_state` (the plant's state vector) over the "
        "loop's grid, recording every channel the three declare. A continuous-time controller is integrated with "
        "the plant from its initial_state(). The controller keeps its state afterwards. TypeError when the three do "
        "not fit together.");
}

}  // namespace mobman::py_bind
