#include "arrays.hpp"

#include <cmath>

namespace mobman::py_bind {

std::string shape_str(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += std::to_string(a.shape(i)) + (a.ndim() == 1 || i + 1 < a.ndim() ? "," : "");
  return s + ")";
}

namespace {
std::string trailing_str(const std::vector<py::ssize_t>& t) {
  std::string s = "(...";
  for (auto d : t) s += "," + std::to_string(d);
  return s + ")";
}
}  // namespace

Array as_float_array(py::handle obj, const char* name) {
  if (py::isinstance<Array>(obj)) return py::reinterpret_borrow<Array>(obj);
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

Batch as_batch(py::handle obj, const char* name, const std::vector<py::ssize_t>& trailing) {
  Batch b;
  b.array = as_float_array(obj, name);
  const auto nt = static_cast<py::ssize_t>(trailing.size());
  const py::ssize_t nd = b.array.ndim();
  bool ok = nd >= nt;
  for (py::ssize_t i = 0; ok && i < nt; ++i) ok = b.array.shape(nd - nt + i) == trailing[static_cast<size_t>(i)];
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

Array new_output(const std::vector<py::ssize_t>& batch_shape, const std::vector<py::ssize_t>& trailing) {
  std::vector<py::ssize_t> shape = batch_shape;
  shape.insert(shape.end(), trailing.begin(), trailing.end());
  return Array(shape);
}

}  // namespace mobman::py_bind
