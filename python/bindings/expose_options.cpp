// mobman._core.options: the domain of a number (mobman/options.hpp) as a
// Python object, for the keys a scenario reads itself (python/mobman/config.py,
// Key): their check and its message are those of every options struct.
#include "options.hpp"

namespace mobman::py_bind {

namespace {

template <class T>
T checked(const options::Domain& d, py::handle v, const std::string& key, const options::Length& length = {}) {
  T value = detail::convert<T>(v, key, length);
  options::validate_value(value, key, d, length, options::Placement::kOwnTable, "");
  return value;
}

}  // namespace

void expose_options(py::module_& m) {
  using options::Domain;
  py::class_<Domain>(m, "Domain", "The allowed values of a number (each entry of a vector): mobman/options.hpp.")
      .def(py::init([](double lower, double upper, bool lower_open, bool upper_open) {
             if (std::isnan(lower) || std::isnan(upper) || lower > upper)
               throw py::value_error("Domain: needs lower <= upper");
             return Domain{lower, upper, lower_open, upper_open, false};
           }),
           py::arg("lower") = -std::numeric_limits<double>::infinity(),
           py::arg("upper") = std::numeric_limits<double>::infinity(), py::arg("lower_open") = false,
           py::arg("upper_open") = false, "Finite numbers between lower and upper (open or closed ends).")
      .def_static("finite", &options::finite)
      .def_static("positive", &options::positive)
      .def_static("non_negative", &options::non_negative)
      .def_static("at_least", &options::at_least, py::arg("lower"))
      .def_static("between", &options::between, py::arg("lower"), py::arg("upper"))
      .def("contains", &Domain::contains, py::arg("value"))
      .def("text", &Domain::text, "'> 0', 'in [0, 1]', ...: the wording of the errors")
      .def(
          "number", [](const Domain& d, py::handle v, const std::string& key) { return checked<double>(d, v, key); },
          py::arg("value"), py::arg("key"), "value as a float; ValueError 'key: must be ...' outside the domain.")
      .def(
          "integer", [](const Domain& d, py::handle v, const std::string& key) { return checked<int>(d, v, key); },
          py::arg("value"), py::arg("key"), "value as an int (an int given, not a float), checked as number().")
      .def(
          "vector",
          [](const Domain& d, py::handle v, const std::string& key, int size) {
            if (size < 1 || size > kMaxParameters) throw py::value_error("vector: size out of range");
            return Eigen::VectorXd(checked<ParameterVector>(d, v, key, options::length(size)));
          },
          py::arg("value"), py::arg("key"), py::arg("size"),
          "value as a float array of `size` entries, each in the domain.")
      .def("__repr__", [](const Domain& d) { return "Domain('" + d.text() + "')"; });
}

}  // namespace mobman::py_bind
