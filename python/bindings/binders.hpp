#pragma once
// Each bind_*.cpp adds one group of methods to the Python class of ArmModel
// (mobman._core.Arm); module.cpp calls them in order.
#include <pybind11/pybind11.h>

#include "arrays.hpp"
#include "mobman/model/arm_model.hpp"

namespace mobman::py_bind {

using PyArm = py::class_<ArmModel>;

void bind_model(py::module_& m, PyArm& arm);
void bind_kinematics(PyArm& arm);
void bind_base(py::module_& m);
void bind_ik(PyArm& arm);
void bind_control(py::module_& m);
void bind_mrac(py::module_& m);

// Applies f(q, out) to every q of a batch (q: (..., dof)), writing an output
// of trailing shape `out_shape` per configuration.
template <class F>
Array map_configurations(const ArmModel& model, py::handle q, const char* name, ShapeRef out_shape, F&& f) {
  const Batch b = as_batch(q, name, {model.dof()});
  Array out = new_output(b.batch_shape, out_shape);
  py::ssize_t out_size = 1;
  for (size_t i = 0; i < out_shape.size; ++i) out_size *= out_shape.data[i];
  double* o = out.mutable_data();
  for (py::ssize_t k = 0; k < b.count; ++k)
    f(Eigen::Map<const Eigen::VectorXd>(b.item(k, model.dof()), model.dof()), o + k * out_size);
  return out;
}

}  // namespace mobman::py_bind
