#include "arrays.hpp"

#include <cmath>

namespace mobman::py_bind {

std::string shape_str(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += std::to_string(a.shape(i)) + (a.ndim() == 1 || i + 1 < a.ndim() ? "," : "");
  return s + ")";
}

namespace {
using npy = py::detail::npy_api;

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
  const auto& api = npy::get();
  if (!api.PyArray_Check_(obj.ptr())) return false;
  const auto* a = py::detail::array_proxy(obj.ptr());
  constexpr int ready = npy::NPY_ARRAY_C_CONTIGUOUS_ | npy::NPY_ARRAY_ALIGNED_;
  return a->descr == float64_descr() && (a->flags & ready) == ready;
}

std::string dtype_str(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

// Re-raises the pending Python error as `type` with the argument's name,
// chained to it; MemoryError and what is not an Exception (KeyboardInterrupt)
// pass through unchanged.
[[noreturn]] void rethrow_named(py::error_already_set& e, PyObject* type, const std::string& message) {
  if (e.matches(PyExc_MemoryError) || !e.matches(PyExc_Exception)) throw e;
  py::raise_from(e, type, message.c_str());
  throw py::error_already_set();
}

// obj as an ndarray of its own dtype (lists and scalars as NumPy reads them).
py::array as_ndarray(py::handle obj, const char* name) {
  if (npy::get().PyArray_Check_(obj.ptr())) return py::reinterpret_borrow<py::array>(obj);
  PyObject* a = npy::get().PyArray_FromAny_(obj.ptr(), nullptr, 0, 0, 0, nullptr);
  if (a) return py::reinterpret_steal<py::array>(a);
  py::error_already_set e;
  const std::string what = std::string(name) + ": expected real numbers, got " +
                           py::str(py::type::handle_of(obj).attr("__name__")).cast<std::string>();
  // NumPy's ValueError is about the shape (ragged lists, too deep), the others about the type.
  rethrow_named(e, e.matches(PyExc_ValueError) ? PyExc_ValueError : PyExc_TypeError, what + " (" + e.what() + ")");
}

bool is_real_number(py::handle x) {
  if (PyBool_Check(x.ptr())) return false;
  if (PyFloat_Check(x.ptr()) || PyLong_Check(x.ptr())) return true;
  static const py::object numbers_real = py::module_::import("numbers").attr("Real");
  static const py::object numpy_bool = py::module_::import("numpy").attr("bool_");
  return !py::isinstance(x, numpy_bool) && py::isinstance(x, numbers_real);
}

// TypeError unless every object of an object array is a real number (not
// bool: a bool argument is a mistake, not 0 or 1).
void require_real_object(py::handle x, const char* name) {
  if (!is_real_number(x))
    throw py::type_error(std::string(name) + ": expected real numbers, got an object array holding " +
                         py::repr(x).cast<std::string>());
}

void require_real_objects(const py::array& a, const char* name) {
  for (py::handle x : a.attr("flat")) require_real_object(x, name);
}

// TypeError unless the dtype holds real numbers: floats, signed or unsigned
// integers, or objects (the first is checked here, so that None or a string
// is a TypeError before any shape check; all of them by to_real_float64).
void require_real_dtype(const py::array& a, const char* name) {
  const char kind = a.dtype().kind();
  if (kind == 'O' && a.size() > 0) require_real_object(a.attr("flat")[py::int_(0)], name);
  if (kind == 'f' || kind == 'i' || kind == 'u' || kind == 'O') return;
  throw py::type_error(std::string(name) + ": expected real numbers (a float or integer dtype), got dtype " +
                       dtype_str(a));
}

// a (of a real dtype) as C-contiguous, aligned, native float64: cast with
// rounding for the wider types (longdouble, 64-bit integers).
Array to_float64(const py::array& a, const char* name) {
  const auto& api = npy::get();
  Py_INCREF(float64_descr());  // stolen by PyArray_FromAny
  PyObject* out = api.PyArray_FromAny_(a.ptr(), float64_descr(), 0, 0,
                                       npy::NPY_ARRAY_C_CONTIGUOUS_ | npy::NPY_ARRAY_ALIGNED_ |
                                           npy::NPY_ARRAY_FORCECAST_ | npy::NPY_ARRAY_ENSUREARRAY_,
                                       nullptr);
  if (out) return py::reinterpret_steal<Array>(out);
  py::error_already_set e;  // e.g. an object array's int too large for a double (OverflowError)
  rethrow_named(e, PyExc_ValueError, std::string(name) + ": cannot convert to float64 (" + e.what() + ")");
}

// to_float64 of an array of a real dtype. An object array is converted
// before its elements are checked, so that one too large for memory (a
// broadcast view of 2^40 elements) fails at the allocation with MemoryError
// instead of after an element-by-element walk.
Array to_real_float64(const py::array& a, const char* name) {
  if (a.dtype().kind() != 'O') return to_float64(a, name);
  Array out;
  try {
    out = to_float64(a, name);
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_MemoryError)) require_real_objects(a, name);  // the TypeError names the element
    throw;
  }
  require_real_objects(a, name);
  return out;
}

void require_finite(const Array& a, const char* name) {
  const double* d = a.data();
  for (py::ssize_t i = 0, n = a.size(); i < n; ++i)
    if (!std::isfinite(d[i])) throw py::value_error(std::string(name) + ": values must be finite (found NaN or inf)");
}

}  // namespace

Array as_float_array(py::handle obj, const char* name) {
  if (is_ready_float64(obj)) return py::reinterpret_borrow<Array>(obj);
  const py::array a = as_ndarray(obj, name);
  require_real_dtype(a, name);
  return to_real_float64(a, name);
}

Batch as_batch(py::handle obj, const char* name, ShapeRef trailing) {
  const bool ready = is_ready_float64(obj);
  const py::array view = ready ? py::reinterpret_borrow<py::array>(obj) : as_ndarray(obj, name);
  if (!ready) require_real_dtype(view, name);
  const auto nt = static_cast<py::ssize_t>(trailing.size);
  const py::ssize_t nd = view.ndim();
  bool ok = nd >= nt;
  for (py::ssize_t i = 0; ok && i < nt; ++i) ok = view.shape(nd - nt + i) == trailing.data[i];
  if (!ok)
    throw py::value_error(std::string(name) + ": expected shape " + trailing_str(trailing) + ", got " +
                          shape_str(view));
  Batch b;
  for (py::ssize_t i = 0; i < nd - nt; ++i) {
    b.batch_shape.push_back(view.shape(i));
    b.count *= view.shape(i);
  }
  b.array = ready ? py::reinterpret_borrow<Array>(obj) : to_real_float64(view, name);
  require_finite(b.array, name);
  return b;
}

double as_scalar(py::handle obj, const char* name) {
  const Batch b = as_batch(obj, name, {});
  if (!b.batch_shape.empty())
    throw py::value_error(std::string(name) + ": expected one number, got shape " + shape_str(b.array));
  return b.array.data()[0];
}

double as_number(py::handle obj, const std::string& name) {
  const Array a = as_float_array(obj, name.c_str());
  if (a.ndim() != 0) throw py::value_error(name + ": expected a number, got shape " + shape_str(a));
  return a.data()[0];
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
  const auto& api = npy::get();
  PyObject* descr = float64_descr();
  Py_INCREF(descr);  // stolen by PyArray_NewFromDescr
  // No data, no strides, flags 0: a new C-ordered array (nonzero flags would mean Fortran order).
  PyObject* out =
      api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, static_cast<int>(nd), dims, nullptr, nullptr, 0, nullptr);
  if (!out) throw py::error_already_set();  // MemoryError (or NumPy's ValueError for a size overflow)
  return py::reinterpret_steal<Array>(out);
}

void check_finite_output(const double* data, py::ssize_t n, const char* inputs, const char* domain) {
  for (py::ssize_t i = 0; i < n; ++i)
    if (!std::isfinite(data[i]))
      throw py::value_error(std::string(inputs) + ": outside the numeric domain (the result is not finite): " +
                            domain);
}

}  // namespace mobman::py_bind
