#pragma once
// The Python boundary: every numeric argument of mobman._core (arrays, lists,
// scalars) goes through as_float_array, which accepts real data of any
// numeric dtype (floats of any precision, signed and unsigned integers,
// object arrays of real numbers) and any layout, and gives a C-contiguous
// float64 array; anything else is a TypeError naming the argument and its
// dtype, a wrong shape or a non-finite value a ValueError, and lack of memory
// a MemoryError. Outputs of the kernels are checked for finiteness here too
// (check_finite_output): finite input gives finite output or a ValueError.
// Batches are any leading dimensions.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <initializer_list>
#include <optional>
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

// obj (array, list, scalar) as C-contiguous float64 (see the top). A
// C-contiguous, aligned, native float64 ndarray is returned as it is
// (checked first: the common case).
Array as_float_array(py::handle obj, const char* name);

// Array whose trailing dimensions are `trailing` (all finite); the leading
// dimensions are the batch shape. The shape is checked before the values are
// converted (a wrong shape costs no copy).
struct Batch {
  Array array;
  std::vector<py::ssize_t> batch_shape;  // empty (no allocation) for a single item
  py::ssize_t count = 1;                 // product of batch_shape
  const double* item(py::ssize_t k, py::ssize_t item_size) const { return array.data() + k * item_size; }
};
Batch as_batch(py::handle obj, const char* name, ShapeRef trailing);

// One finite real number (a Python or NumPy scalar, or a 0-d array).
double as_scalar(py::handle obj, const char* name);
// One real number that may be NaN or inf: a table's value whose domain the
// caller's validation states (e.g. a joint limit of inf: unknown).
double as_number(py::handle obj, const std::string& name);

// A Python argument that is one real number, converted by real(); any object
// is accepted by the dispatch, so that the error comes from as_scalar and
// names the argument. Stubs show it as float.
inline int any_object(PyObject*) { return 1; }
class RealArg : public py::object {
  PYBIND11_OBJECT_DEFAULT(RealArg, py::object, any_object)
};
inline double real(const RealArg& a, const char* name) { return as_scalar(a, name); }

// New (uninitialised) float64 array of shape batch_shape + trailing.
Array new_output(ShapeRef batch_shape, ShapeRef trailing);

// ValueError unless data[0..n) are all finite: the kernel was given finite
// `inputs` (e.g. "q, qd") outside its numeric domain (`domain`).
void check_finite_output(const double* data, py::ssize_t n, const char* inputs, const char* domain);
inline void check_finite_output(const Array& out, const char* inputs, const char* domain) {
  check_finite_output(out.data(), out.size(), inputs, domain);
}

// The numeric domains of the kernel families, as the errors state them
// (docs/design.md, "The Python boundary").
inline constexpr const char* kDynamicsDomain =
    "the dynamics kernels need |qd|^2, |qdd|, |tau|, gravity and the base motion small enough that the torques and "
    "accelerations stay within double range (|qd| below about 1e150 for the LWA3)";
inline constexpr const char* kKinematicsDomain =
    "the kinematics kernels need configurations whose poses stay within double range";
inline constexpr const char* kBaseDomain =
    "the base's kernels need speeds and states small enough that their products stay within double range";
inline constexpr const char* kPlantDomain =
    "the plants need states, inputs and times whose derivatives stay within double range";
inline constexpr const char* kSignalDomain =
    "references and filters need times and values whose results stay within double range";

// Releases the GIL for batches of at least kGilItems items: below that the
// release and the reacquisition (which can wait for another thread's switch
// interval) cost more than the kernels.
inline constexpr py::ssize_t kGilItems = 32;
class ReleaseGilFor {
 public:
  explicit ReleaseGilFor(py::ssize_t items) {
    if (items >= kGilItems) release_.emplace();
  }

 private:
  std::optional<py::gil_scoped_release> release_;
};

}  // namespace mobman::py_bind

template <>
struct pybind11::detail::handle_type_name<mobman::py_bind::RealArg> {
  static constexpr auto name = const_name("float");
};
