#include "arrays.hpp"

#include <cmath>

namespace mobman::py_bind {

std::string shape_str(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += std::to_string(a.shape(i)) + (a.ndim() == 1 || i + 1 < a.ndim() ? "," : "");
  return s + ")";
}

namespace {
std::string trailing_str(ShapeRef t) {
  std::string s = "(...";
  for (size_t i = 0; i < t.size; ++i) s += "," + std::to_string(t.data[i]);
  return s + ")";
}

// NumPy's float64 descriptor (a singleton), kept for the life of the module.
PyObject* float64_descr() {
  static PyObject* d = py::dtype::of<double>().release().ptr();
  return d;
}

// An ndarray that can be used as it is: native float64, C-contiguous, aligned.
bool is_ready_float64(py::handle obj) {
  const auto& api = py::detail::npy_api::get();
  if (!api.PyArray_Check_(obj.ptr())) return false;
  const auto* a = py::detail::array_proxy(obj.ptr());
  constexpr int ready = py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_ | py::detail::npy_api::NPY_ARRAY_ALIGNED_;
  return a->descr == float64_descr() && (a->flags & ready) == ready;
}
}  // namespace

Array as_float_array(py::handle obj, const char* name) {
  if (is_ready_float64(obj) || py::isinstance<Array>(obj)) return py::reinterpret_borrow<Array>(obj);
  py::array a;
  try {
    a = py::array::ensure(obj);
  } catch (py::error_already_set&) {
  }
  if (!a) throw py::value_error(std::string(name) + ": expected an array of real numbers");
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error(std::string(name) + ": expected real numbers, got dtype " +
                          py::str(a.dtype()).cast<std::string>());
  return Array::ensure(a);
}

Batch as_batch(py::handle obj, const char* name, ShapeRef trailing) {
  Batch b;
  b.array = as_float_array(obj, name);
  const auto nt = static_cast<py::ssize_t>(trailing.size);
  const py::ssize_t nd = b.array.ndim();
  bool ok = nd >= nt;
  for (py::ssize_t i = 0; ok && i < nt; ++i) ok = b.array.shape(nd - nt + i) == trailing.data[i];
  if (!ok)
    throw py::value_error(std::string(name) + ": expected shape " + trailing_str(trailing) + ", got " +
                          shape_str(b.array));
  for (py::ssize_t i = 0; i < nd - nt; ++i) {
    b.batch_shape.push_back(b.array.shape(i));
    b.count *= b.array.shape(i);
  }
  const double* d = b.array.data();
  for (py::ssize_t i = 0, n = b.array.size(); i < n; ++i)
    if (!std::isfinite(d[i])) throw py::value_error(std::string(name) + ": values must be finite (found NaN or inf)");
  return b;
}

Array new_output(ShapeRef batch_shape, ShapeRef trailing) {
  // NumPy's C API directly: py::array's constructor copies the shape and
  // strides into vectors, which costs more than a single kinematics call.
  constexpr size_t kMaxDims = 64;  // NPY_MAXDIMS of NumPy 2
  const size_t nd = batch_shape.size + trailing.size;
  if (nd > kMaxDims)
    throw py::value_error("output would have " + std::to_string(nd) + " dimensions, NumPy allows " +
                          std::to_string(kMaxDims));
  Py_intptr_t dims[kMaxDims];
  for (size_t i = 0; i < batch_shape.size; ++i) dims[i] = batch_shape.data[i];
  for (size_t i = 0; i < trailing.size; ++i) dims[batch_shape.size + i] = trailing.data[i];
  const auto& api = py::detail::npy_api::get();
  PyObject* descr = float64_descr();
  Py_INCREF(descr);  // stolen by PyArray_NewFromDescr
  // No data, no strides, flags 0: a new C-ordered array (nonzero flags would mean Fortran order).
  PyObject* out =
      api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, static_cast<int>(nd), dims, nullptr, nullptr, 0, nullptr);
  if (!out) throw py::error_already_set();
  return py::reinterpret_steal<Array>(out);
}

}  // namespace mobman::py_bind
