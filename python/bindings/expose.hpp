#pragma once
// The bindings of mobman._core, one expose_<folder>.cpp per folder of
// cpp/include/mobman (module.cpp calls them in order), and what they share:
// the Python class of ArmModel (mobman._core.Arm, extended by several files),
// the batch helpers of the arm's kernels, logs and run results as numpy.
#include <pybind11/pybind11.h>

#include <array>
#include <string>
#include <utility>

#include "arrays.hpp"
#include "mobman/model/arm_model.hpp"
#include "mobman/model/mobile_manipulator.hpp"
#include "mobman/references/base_trajectory.hpp"
#include "mobman/references/joint_reference.hpp"
#include "mobman/sim/run.hpp"

namespace mobman::py_bind {

using PyArm = py::class_<ArmModel>;
using PyMobileManipulator = py::class_<MobileManipulator>;

void expose_model(py::module_& m, PyArm& arm, PyMobileManipulator& mm);
void expose_kinematics(PyArm& arm, PyMobileManipulator& mm);
void expose_ik(PyArm& arm);
void expose_dynamics(PyArm& arm);
void expose_whole_body_dynamics(PyMobileManipulator& mm);
void expose_base(py::module_& m);
void expose_control(py::module_& m);
void expose_plants(py::module_& m);
void expose_references(py::module_& m);
void expose_sim(py::module_& m);
void expose_experiments(py::module_& m);
void expose_whole_body(py::module_& m, py::module_& control, py::module_& plants, py::module_& references,
                       py::module_& experiments);
void expose_traction(py::module_& m, py::module_& control, py::module_& plants, py::module_& references,
                     py::module_& experiments);

// One pose from a (4, 4) array: a proper rotation and the last row [0, 0, 0, 1] (ValueError naming `name`).
Pose pose_arg(py::handle h, const char* name);

// The first `rows` samples of every channel: name -> (rows,) or (rows, width).
py::dict log_to_dict(const sim::Log& log, py::ssize_t rows);
// A base trajectory from its table: type = line, circle, figure_eight, sine or
// waypoints and that kind's keys (docs/base.md); errors name `where`.<key>.
BaseTrajectory reference_from_dict(const py::dict& d, double x_icr, const std::string& where = "reference");
// A feasibility report as a dict (feasible, complete, violations, ...).
py::dict report_to_dict(const FeasibilityReport& r);

// A fixed-size vector from any sequence of N finite numbers (`name` in errors).
template <int N>
Eigen::Matrix<double, N, 1> vecN(py::handle v, const std::string& name) {
  const Batch b = as_batch(v, name.c_str(), {N});
  if (!b.batch_shape.empty()) throw py::value_error(name + ": expected " + std::to_string(N) + " numbers");
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(b.array.data());
}

// Applies f(q, out) to every q of a batch (q: (..., dof)), writing an output
// of trailing shape `out_shape` per configuration, without the GIL for a
// large batch (f must not touch Python); a non-finite output is a ValueError
// stating the kernel's numeric `domain`.
template <class F>
Array map_configurations(const ArmModel& model, py::handle q, const char* name, ShapeRef out_shape,
                         const char* domain, F&& f) {
  const Batch b = as_batch(q, name, {model.dof()});
  Array out = new_output(b.batch_shape, out_shape);
  py::ssize_t out_size = 1;
  for (size_t i = 0; i < out_shape.size; ++i) out_size *= out_shape.data[i];
  double* o = out.mutable_data();
  {
    const ReleaseGilFor unlocked(b.count);
    for (py::ssize_t k = 0; k < b.count; ++k)
      f(Eigen::Map<const Eigen::VectorXd>(b.item(k, model.dof()), model.dof()), o + k * out_size);
  }
  check_finite_output(out, name, domain);
  return out;
}

// K batched inputs (input i: (..., widths[i]), validated under its own name)
// that must share one batch shape: the states (q, qd, qdd, tau ...) of the
// dynamics kernels, (q, eta) of the mobile manipulator's. item(i, k) is input
// i of state k.
template <size_t K>
struct StateBatch {
  std::array<Batch, K> inputs;
  std::array<int, K> widths;
  const std::vector<py::ssize_t>& batch_shape() const { return inputs[0].batch_shape; }
  py::ssize_t count() const { return inputs[0].count; }
  Eigen::Map<const Eigen::VectorXd> item(size_t i, py::ssize_t k) const {
    return Eigen::Map<const Eigen::VectorXd>(inputs[i].item(k, widths[i]), widths[i]);
  }
};

namespace detail {
template <size_t K, size_t... I>
StateBatch<K> make_states(const std::array<int, K>& widths, const std::array<std::pair<py::handle, const char*>, K>& in,
                          std::index_sequence<I...>) {
  return StateBatch<K>{{as_batch(in[I].first, in[I].second, {widths[I]})...}, widths};
}
template <size_t K, class F, size_t... I>
void call_with_items(const StateBatch<K>& s, py::ssize_t k, double* out, F& f, std::index_sequence<I...>) {
  f(s.item(I, k)..., out);
}
}  // namespace detail

template <size_t K>
StateBatch<K> as_states(const std::array<int, K>& widths, const std::array<std::pair<py::handle, const char*>, K>& in) {
  StateBatch<K> s = detail::make_states<K>(widths, in, std::make_index_sequence<K>{});
  for (size_t i = 1; i < K; ++i)
    if (s.inputs[i].batch_shape != s.inputs[0].batch_shape)
      throw py::value_error(std::string(in[i].second) + ": batch shape " + shape_str(s.inputs[i].array) +
                            " does not match " + in[0].second + "'s " + shape_str(s.inputs[0].array));
  return s;
}
template <size_t K>
StateBatch<K> as_states(const ArmModel& model, const std::array<std::pair<py::handle, const char*>, K>& in) {
  std::array<int, K> widths;
  widths.fill(model.dof());
  return as_states(widths, in);
}

// The names of K inputs as one string for errors: "q, qd, qdd".
template <size_t K>
std::string input_names(const std::array<std::pair<py::handle, const char*>, K>& in) {
  std::string s;
  for (const auto& [_, name] : in) s += (s.empty() ? "" : ", ") + std::string(name);
  return s;
}

// Applies f(x_0, ..., x_{K-1}, out) to every state of K inputs (as_states),
// writing an output of trailing shape `out_shape` per state, as
// map_configurations does (GIL, finiteness).
template <size_t K, class F>
Array map_states(const StateBatch<K>& s, const std::array<std::pair<py::handle, const char*>, K>& in,
                 const std::vector<py::ssize_t>& out_shape, const char* domain, F&& f) {
  Array out = new_output(s.batch_shape(), out_shape);
  py::ssize_t out_size = 1;
  for (auto d : out_shape) out_size *= d;
  double* o = out.mutable_data();
  {
    const ReleaseGilFor unlocked(s.count());
    for (py::ssize_t k = 0; k < s.count(); ++k)
      detail::call_with_items(s, k, o + k * out_size, f, std::make_index_sequence<K>{});
  }
  check_finite_output(out, input_names(in).c_str(), domain);
  return out;
}

template <size_t K, class F>
Array map_states(const ArmModel& model, const std::array<std::pair<py::handle, const char*>, K>& in,
                 const std::vector<py::ssize_t>& out_shape, const char* domain, F&& f) {
  return map_states(as_states(model, in), in, out_shape, domain, std::forward<F>(f));
}

}  // namespace mobman::py_bind
