#pragma once
// Options structs (mobman/options.hpp) as Python classes, from their
// declaration alone: bind_options<O>(scope, "Name", doc) gives
//   Name(**values)              every key given (unknown, missing, wrong type: ValueError naming the key)
//   Name.from_dict(d, where)    the same from a TOML table; `where` prefixes the keys in errors
//   o.key                       a property per field (checked on assignment; o.lambda_ for a
//                               key that is a Python keyword)
//   o.to_dict(), o.replace(**changes), Name.keys(), repr
// Values are converted strictly: numbers are int or float (not bool), an int
// field takes an int, bools are bools, enums their names, vectors sequences
// of the declared length (a number for a one-entry ParameterVector).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <set>
#include <string>

#include "arrays.hpp"
#include "mobman/options.hpp"

namespace mobman::py_bind {

namespace detail {

inline std::string py_repr(py::handle v) { return py::repr(v).cast<std::string>(); }

[[noreturn]] inline void wrong_type(const std::string& key, const std::string& expected, py::handle v) {
  throw py::value_error(key + ": expected " + expected + ", got " + py_repr(v));
}

inline bool is_bool(py::handle v) {
  return py::isinstance<py::bool_>(v) || py::isinstance(v, py::module_::import("numpy").attr("bool_"));
}
inline bool is_integer(py::handle v) {
  return !is_bool(v) && (py::isinstance<py::int_>(v) || py::isinstance(v, py::module_::import("numpy").attr("integer")));
}
inline bool is_number(py::handle v) {
  return is_integer(v) || py::isinstance<py::float_>(v) ||
         py::isinstance(v, py::module_::import("numpy").attr("floating"));
}

inline Array vector_of(py::handle v, const std::string& key, const std::string& expected) {
  if (py::isinstance<py::str>(v) || py::isinstance<py::dict>(v) || is_bool(v)) wrong_type(key, expected, v);
  // NumPy would read true as 1.0 in a list of numbers: an entry must be a number itself.
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v))
    for (const py::handle x : v)
      if (!is_number(x)) wrong_type(key, expected, v);
  try {
    return as_float_array(v, key.c_str());  // the boundary's conversion (arrays.hpp)
  } catch (py::type_error&) {
    wrong_type(key, expected, v);
  } catch (py::error_already_set& e) {
    // MemoryError, and numbers beyond float64 (the boundary's ValueError names the key)
    if (e.matches(PyExc_MemoryError) || e.matches(PyExc_ValueError)) throw;
    wrong_type(key, expected, v);
  }
}

template <class O>
O from_dict(const py::dict& d, const std::string& where);
template <class O>
void fill(O& o, const py::dict& d, const std::string& where, std::set<std::string>& used);
template <class O>
py::dict to_dict(const O& o);
template <class O>
void allowed_keys(std::set<std::string>& keys);

template <class T>
T convert(py::handle v, const std::string& key, const options::Length& length) {
  if constexpr (std::is_same_v<T, double>) {
    if (!is_number(v)) wrong_type(key, "a number", v);
    const double x = PyFloat_AsDouble(v.ptr());  // an int beyond float64 raises OverflowError
    if (x == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      throw py::value_error(key + ": " + py_repr(v) + " does not fit in a float64 number");
    }
    return x;
  } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>) {
    if (!is_integer(v)) wrong_type(key, "an integer", v);
    const py::object i = py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr()));
    if (!i) throw py::error_already_set();
    int overflow = 0;
    const long long x = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
    if (overflow != 0 || x < std::numeric_limits<T>::min() || x > std::numeric_limits<T>::max())
      throw py::value_error(key + ": " + py_repr(v) + " is out of the range of an integer option");
    return static_cast<T>(x);
  } else if constexpr (std::is_same_v<T, bool>) {
    if (!is_bool(v)) wrong_type(key, "true or false", v);
    return v.cast<bool>();
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!py::isinstance<py::str>(v)) wrong_type(key, "a string", v);
    return v.cast<std::string>();
  } else if constexpr (std::is_enum_v<T>) {
    if (py::isinstance<py::str>(v)) {
      const std::string s = v.cast<std::string>();
      for (const auto& [e, name] : options::EnumNames<T>::values)
        if (s == name) return e;
    }
    wrong_type(key, "one of " + options::enum_choices<T>(), v);
  } else if constexpr (options::is_fixed_vector<T>::value) {
    constexpr int n = T::RowsAtCompileTime;
    const std::string expected = std::to_string(n) + " numbers";
    const Array a = vector_of(v, key, expected);
    if (a.ndim() != 1 || a.shape(0) != n) wrong_type(key, expected, v);
    return Eigen::Map<const T>(a.data());
  } else if constexpr (std::is_same_v<T, ParameterVector>) {
    const std::string expected = length.max == 1 ? "a number" : "a list of numbers";
    if (is_number(v)) {
      if (length.max < 1) wrong_type(key, expected, v);
      return ParameterVector::Constant(1, v.cast<double>());
    }
    const Array a = vector_of(v, key, expected);
    if (a.ndim() != 1 || a.shape(0) > kMaxParameters) wrong_type(key, expected, v);
    return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
  } else if constexpr (options::is_optional<T>::value) {
    using U = typename T::value_type;
    if (v.is_none()) return std::nullopt;
    return convert<U>(v, key, length);
  } else {
    static_assert(options::has_fields<T>::value, "unsupported option type");
    if (py::isinstance<T>(v)) return v.cast<T>();
    if (!py::isinstance<py::dict>(v)) wrong_type(key, "a table", v);
    return from_dict<T>(py::reinterpret_borrow<py::dict>(v), key);
  }
}

template <class T>
py::object to_python(const T& v) {
  if constexpr (std::is_enum_v<T>) {
    return py::str(options::enum_name(v));
  } else if constexpr (std::is_same_v<T, ParameterVector>) {
    return py::cast(Eigen::VectorXd(v));
  } else if constexpr (options::is_optional<T>::value) {
    return v ? to_python(*v) : py::none();
  } else if constexpr (options::has_fields<T>::value) {
    return to_dict(v);
  } else {
    return py::cast(v);
  }
}

template <class O>
void allowed_keys(std::set<std::string>& keys) {
  options::for_each_field<O>([&](const auto& f) {
    using T = typename std::decay_t<decltype(f)>::value_type;
    if constexpr (options::has_fields<T>::value) {
      if (f.placement == options::Placement::kInline) return allowed_keys<T>(keys);
    }
    keys.insert(f.table ? f.table : f.key);
  });
}

// The keys of O's fields that sit in the sub-table `table` (in_table).
template <class O>
std::set<std::string> keys_in_table(const std::string& table) {
  std::set<std::string> keys;
  options::for_each_field<O>([&](const auto& f) {
    if (f.table && table == f.table) keys.insert(f.key);
  });
  return keys;
}

[[noreturn]] inline void unknown_key(const std::string& key, const std::set<std::string>& allowed) {
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw py::value_error(key + ": unknown key; allowed: " + list);
}

// The sub-table `table` of d (in_table fields), refusing a value that is not a
// table and keys that no field of O declares there; an empty dict if absent.
template <class O>
py::dict sub_table(const py::dict& d, const char* table, const std::string& where) {
  const std::string path = options::join(where, table);
  if (!d.contains(table)) return py::dict();
  const py::handle t = d[table];
  if (!py::isinstance<py::dict>(t)) wrong_type(path, "a table", t);
  const py::dict sub = py::reinterpret_borrow<py::dict>(t);
  const std::set<std::string> allowed = keys_in_table<O>(table);
  for (const auto& [k, _] : sub) {
    const std::string key = py::str(k);
    if (!allowed.count(key)) unknown_key(options::join(path, key), allowed);
  }
  return sub;
}

template <class O>
void fill(O& o, const py::dict& d, const std::string& where, std::set<std::string>& used) {
  options::for_each_field<O>([&](const auto& f) {
    using T = typename std::decay_t<decltype(f)>::value_type;
    if constexpr (options::has_fields<T>::value) {
      if (f.placement == options::Placement::kInline) return fill(o.*(f.member), d, where, used);
    }
    const std::string key = options::join(where, options::path_of(f));
    const py::dict table = f.table ? sub_table<O>(d, f.table, where) : d;
    if (table.contains(f.key)) {
      used.insert(f.key);
      o.*(f.member) = convert<T>(table[f.key], key, f.length);
    } else if (f.fallback) {
      o.*(f.member) = *f.fallback;
    } else if constexpr (options::is_optional<T>::value) {
      o.*(f.member) = std::nullopt;
    } else {
      throw py::value_error(key + ": missing");
    }
  });
}

template <class O>
O from_dict(const py::dict& d, const std::string& where) {
  std::set<std::string> allowed;
  allowed_keys<O>(allowed);
  for (const auto& [k, _] : d) {
    const std::string key = py::str(k);
    if (!allowed.count(key)) unknown_key(options::join(where, key), allowed);
  }
  O o{};
  std::set<std::string> used;
  fill(o, d, where, used);
  options::validate(o, where);
  return o;
}

template <class O>
void put_fields(const O& o, py::dict& d) {
  options::for_each_field<O>([&](const auto& f) {
    using T = typename std::decay_t<decltype(f)>::value_type;
    if constexpr (options::has_fields<T>::value) {
      if (f.placement == options::Placement::kInline) return put_fields(o.*(f.member), d);
    }
    if (f.table) {
      if (!d.contains(f.table)) d[f.table] = py::dict();
      d[f.table][f.key] = to_python(o.*(f.member));
    } else {
      d[f.key] = to_python(o.*(f.member));
    }
  });
}

template <class O>
py::dict to_dict(const O& o) {
  py::dict d;
  put_fields(o, d);
  return d;
}

// The documentation line of a field: its meaning and allowed values.
template <class F>
std::string field_doc(const F& f) {
  using T = typename F::value_type;
  std::string doc = f.doc;
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, std::int64_t> ||
                options::is_fixed_vector<T>::value ||
                std::is_same_v<T, ParameterVector>)
    doc += " (" + f.domain.text() + ")";
  else if constexpr (std::is_enum_v<T>)
    doc += " (one of " + options::enum_choices<T>() + ")";
  return doc;
}

// The Python attribute of a key: the key, or key_ where it is a Python keyword
// (`lambda`); tables and keyword arguments keep the key itself.
inline std::string attribute_name(const char* key) {
  const bool keyword = py::module_::import("keyword").attr("iskeyword")(key).cast<bool>();
  return keyword ? std::string(key) + "_" : std::string(key);
}

template <class O>
void add_properties(py::class_<O>& cls, const std::string& prefix) {
  options::for_each_field<O>([&](const auto& f) {
    using F = std::decay_t<decltype(f)>;
    using T = typename F::value_type;
    auto member = f.member;
    const std::string key = options::path_of(f);
    py::cpp_function getter;  // nested structs (inline ones too): the nested object itself
    if constexpr (options::has_fields<T>::value) {
      getter = py::cpp_function([member](O& o) -> T& { return o.*member; }, py::return_value_policy::reference_internal);
    } else if constexpr (std::is_enum_v<T>) {
      getter = py::cpp_function([member](const O& o) { return std::string(options::enum_name(o.*member)); });
    } else if constexpr (std::is_same_v<T, ParameterVector>) {
      getter = py::cpp_function([member](const O& o) { return Eigen::VectorXd(o.*member); });
    } else if constexpr (options::is_optional<T>::value) {
      getter = py::cpp_function([member](py::object self) -> py::object {
        auto& v = self.cast<O&>().*member;
        if (!v) return py::none();
        if constexpr (options::has_fields<typename T::value_type>::value)
          return py::cast(&*v, py::return_value_policy::reference_internal, self);
        else
          return py::cast(*v);
      });
    } else {
      getter = py::cpp_function([member](const O& o) { return o.*member; });
    }
    const options::Domain domain = f.domain;
    const options::Length length = f.length;
    const options::Placement placement = f.placement;
    const std::string where = prefix;
    py::cpp_function setter([member, key, domain, length, placement, where](O& o, py::handle v) {
      T value = convert<T>(v, key, length);
      options::validate_value(value, key, domain, length, placement, where);
      o.*member = std::move(value);
    });
    cls.def_property(attribute_name(f.key).c_str(), getter, setter, field_doc(f).c_str());
  });
}

}  // namespace detail

template <class O>
py::class_<O> bind_options(py::handle scope, const char* name, const char* doc) {
  std::string full = std::string(doc) + "\n\nKeys:\n";
  options::for_each_field<O>([&](const auto& f) { full += "  " + options::path_of(f) + ": " + detail::field_doc(f) + "\n"; });
  py::class_<O> cls(scope, name, full.c_str());
  const std::string type_name = name;
  cls.def(py::init([type_name](py::kwargs values) { return detail::from_dict<O>(values, ""); }),
          "Every key given as a keyword (see the class documentation).")
      .def_static(
          "from_dict", [](const py::dict& d, const std::string& where) { return detail::from_dict<O>(d, where); },
          py::arg("table"), py::arg("where") = "",
          "From a dict (a TOML table); `where` is the table's key path, which prefixes the keys in errors.")
      .def("to_dict", &detail::to_dict<O>, "The values as a dict (from_dict(o.to_dict()) == o).")
      .def(
          "replace",
          [](const O& o, py::kwargs changes) {
            py::dict d = detail::to_dict(o);
            for (const auto& [k, v] : changes) d[k] = v;
            return detail::from_dict<O>(d, "");
          },
          "A copy with some keys changed (checked as in the constructor).")
      .def_static("keys", [] {
        std::set<std::string> keys;
        detail::allowed_keys<O>(keys);
        return std::vector<std::string>(keys.begin(), keys.end());
      }, "The keys of a table of this type.")
      .def("__repr__", [type_name](const O& o) {
        return type_name + "(" + py::str(detail::to_dict(o)).cast<std::string>() + ")";
      });
  detail::add_properties(cls, "");
  return cls;
}

}  // namespace mobman::py_bind
