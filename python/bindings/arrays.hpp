#pragma once
// Checks at the Python boundary: every array argument is converted to a
// C-contiguous float64 array of the expected trailing shape, with finite
// values, or refused with a ValueError naming the argument. Batches are any
// leading dimensions.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <initializer_list>
#include <string>
#include <vector>

namespace mobman::py_bind {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style>;

std::string shape_str(const py::array& a);

// A shape passed by reference: a braced list ({dof}, {4, 4}) or a vector,
// without copying it to the heap (single calls are dominated by such costs).
struct ShapeRef {
  const py::ssize_t* data;
  size_t size;
  ShapeRef(std::initializer_list<py::ssize_t> l) : data(l.begin()), size(l.size()) {}
  ShapeRef(const std::vector<py::ssize_t>& v) : data(v.data()), size(v.size()) {}
};

// Converts obj (array, list, scalar) to float64; refuses non-numeric, boolean
// and complex data. A C-contiguous, aligned, native float64 ndarray is
// returned as it is (checked first: the common case).
Array as_float_array(py::handle obj, const char* name);

// Array whose trailing dimensions are `trailing` (all finite); the leading
// dimensions are the batch shape. `expected` is shown in errors, e.g. "(7,)".
struct Batch {
  Array array;
  std::vector<py::ssize_t> batch_shape;  // empty (no allocation) for a single item
  py::ssize_t count = 1;                 // product of batch_shape
  const double* item(py::ssize_t k, py::ssize_t item_size) const { return array.data() + k * item_size; }
};
Batch as_batch(py::handle obj, const char* name, ShapeRef trailing);

// New (uninitialised) float64 array of shape batch_shape + trailing.
Array new_output(ShapeRef batch_shape, ShapeRef trailing);

}  // namespace mobman::py_bind
