#pragma once
// Options declared once. Every options struct of a plant, controller,
// reference or experiment lists its fields -- key, member, allowed values,
// meaning -- in a static fields() function (in the spirit of ros2's
// generate_parameter_library):
//
//   struct KinematicTrackingGains {
//     double k_x = kUnset;  // no default here: the data files give the values
//     static auto fields() {
//       return std::make_tuple(option("k_x", &KinematicTrackingGains::k_x, positive(), "[1/s] ..."));
//     }
//   };
//
// and everything else reads that declaration: validate() below (the check
// and its message, which names the key), the Python classes and their
// type stubs (python/bindings/options.hpp: constructor from keywords or a
// TOML table, properties, to_dict), and the configuration loader
// (python/mobman/config.py). A struct may add cross-field rules in a member
// `void check(const std::string& where) const`.
//
// Field kinds: double, int and int64_t (with a Domain), bool, enums (with EnumNames),
// fixed-size Eigen vectors (each entry in the Domain), ParameterVector (a
// length range and a Domain per entry), std::string, nested options structs
// (their own table, or `inline` into the parent's table) and
// std::optional of a nested struct (a feature that may be absent).
//
// A flat struct whose file groups its keys in sub-tables declares each
// field's table: in_table("geometry", option("mass", ...)) is the key
// "geometry.mass" in validate(), in Python and in a file (BaseParams).
//
// Values are never defaulted in the structs (kUnset, which validate()
// refuses): the data files in python/mobman/data are the only defaults. A
// field may declare a default only for a neutral setting (1 integration
// substep, no ball constraint) that a configuration need not mention.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "mobman/fwd.hpp"
#include "mobman/model/model_error.hpp"

namespace mobman {

// The value of a number that no configuration has set.
inline constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();

namespace options {

// The allowed values of a number (each entry of a vector).
struct Domain {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = false, upper_open = false;
  bool infinite = false;  // +-inf allowed (e.g. an unbounded side of a box)

  bool contains(double v) const noexcept {
    if (std::isnan(v) || (!infinite && !std::isfinite(v))) return false;
    if (std::isinf(v)) return true;
    return (lower_open ? v > lower : v >= lower) && (upper_open ? v < upper : v <= upper);
  }
  // "finite", "> 0", ">= 0", "in [0, 1]", "in (0, 2)", "finite or +-inf", ...
  std::string text() const;
};

inline Domain finite() { return {}; }
inline Domain positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Domain non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
inline Domain at_least(double a) { return {a, std::numeric_limits<double>::infinity(), false, false}; }
inline Domain between(double a, double b) { return {a, b, false, false}; }
inline Domain open_between(double a, double b) { return {a, b, true, true}; }
inline Domain extended(Domain d) {
  d.infinite = true;
  return d;
}

// Allowed lengths of a ParameterVector.
struct Length {
  int min = 1, max = kMaxParameters;
};
inline Length length(int n) { return {n, n}; }
inline Length length(int min, int max) { return {min, max}; }

// The names of an enum's values in configurations and in Python: specialise
//   template <> struct EnumNames<E> { static constexpr std::pair<E, const char*> values[] = {...}; };
template <class E>
struct EnumNames;

template <class E>
const char* enum_name(E e) noexcept {
  for (const auto& [v, name] : EnumNames<E>::values)
    if (v == e) return name;
  return "?";
}
template <class E>
std::string enum_choices() {
  std::string s;
  for (const auto& [v, name] : EnumNames<E>::values) s += (s.empty() ? "'" : ", '") + std::string(name) + "'";
  return s;
}

enum class Placement { kOwnTable, kInline };

template <class Owner, class T>
struct Field {
  using owner_type = Owner;
  using value_type = T;
  const char* key;
  T Owner::*member;
  Domain domain;
  const char* doc;
  Length length;                      // ParameterVector only
  Placement placement = Placement::kOwnTable;  // nested structs only
  std::optional<T> fallback;          // the declared neutral default, if any
  const char* table = nullptr;        // the sub-table holding the key, for a flat struct whose file groups its keys
};

// A number, a vector of numbers or a ParameterVector with its domain.
template <class Owner, class T>
Field<Owner, T> option(const char* key, T Owner::*member, Domain domain, const char* doc) {
  return {key, member, domain, doc, {}, Placement::kOwnTable, std::nullopt};
}
// A ParameterVector with its allowed lengths.
template <class Owner>
Field<Owner, ParameterVector> option(const char* key, ParameterVector Owner::*member, Length length, Domain domain,
                                     const char* doc) {
  return {key, member, domain, doc, length, Placement::kOwnTable, std::nullopt};
}
// A bool, an enum, a string or a nested options struct (its own table).
template <class Owner, class T>
Field<Owner, T> option(const char* key, T Owner::*member, const char* doc) {
  return {key, member, {}, doc, {}, Placement::kOwnTable, std::nullopt};
}
// A nested options struct whose keys sit in the parent's table.
template <class Owner, class T>
Field<Owner, T> inline_options(const char* name, T Owner::*member, const char* doc) {
  return {name, member, {}, doc, {}, Placement::kInline, std::nullopt};
}
// The same field with a neutral default a configuration need not give.
template <class Owner, class T>
Field<Owner, T> with_default(Field<Owner, T> f, T value) {
  f.fallback = std::move(value);
  return f;
}

// The same field with its key in the sub-table `table` of the struct's
// table (in a file and in errors: "table.key"), the struct itself flat.
template <class Owner, class T>
Field<Owner, T> in_table(const char* table, Field<Owner, T> f) {
  f.table = table;
  return f;
}

// ---- traits of the field kinds
template <class T, class = void>
struct has_fields : std::false_type {};
template <class T>
struct has_fields<T, std::void_t<decltype(T::fields())>> : std::true_type {};

template <class T, class = void>
struct has_check : std::false_type {};
template <class T>
struct has_check<T, std::void_t<decltype(std::declval<const T&>().check(std::declval<const std::string&>()))>>
    : std::true_type {};

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};

template <class T>
struct is_fixed_vector : std::false_type {};
template <int N>
struct is_fixed_vector<Eigen::Matrix<double, N, 1>> : std::bool_constant<(N > 0)> {};

// Calls f(field) for every field of O.
template <class O, class F>
void for_each_field(F&& f) {
  std::apply([&](const auto&... field) { (f(field), ...); }, O::fields());
}

// "where.key", or "key" at the top.
inline std::string join(const std::string& where, const char* key) {
  return where.empty() ? std::string(key) : where + "." + key;
}
inline std::string join(const std::string& where, const std::string& key) { return join(where, key.c_str()); }

// The path of a field's key within its struct's table: "key", or "table.key".
template <class F>
std::string path_of(const F& f) {
  return f.table ? std::string(f.table) + "." + f.key : std::string(f.key);
}

// The path of O's field `key` under `where` (for the messages of a struct's check()).
template <class O>
std::string key_of(const std::string& where, const char* key);

[[noreturn]] void refuse(const std::string& key, const std::string& what);

template <class O>
void validate(const O& o, const std::string& where = "");

template <class T>
void validate_value(const T& v, const std::string& key, const Domain& d, const Length& length, Placement placement,
                    const std::string& where) {
  if constexpr (std::is_same_v<T, double>) {
    if (!d.contains(v)) refuse(key, "must be " + d.text() + ", got " + format_value(v));
  } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>) {
    if (!d.contains(static_cast<double>(v)))
      refuse(key, "must be an integer " + d.text() + ", got " + std::to_string(v));
  } else if constexpr (is_fixed_vector<T>::value) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (!d.contains(v(i)))
        refuse(key, "entry " + std::to_string(i) + " must be " + d.text() + ", got " + format_value(v(i)));
  } else if constexpr (std::is_same_v<T, ParameterVector>) {
    if (v.size() < length.min || v.size() > length.max)
      refuse(key, "needs " + (length.min == length.max ? std::to_string(length.min)
                                                      : std::to_string(length.min) + " to " + std::to_string(length.max)) +
                      " entries, got " + std::to_string(v.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (!d.contains(v(i)))
        refuse(key, "entry " + std::to_string(i) + " must be " + d.text() + ", got " + format_value(v(i)));
  } else if constexpr (is_optional<T>::value) {
    if (v) validate_value(*v, key, d, length, Placement::kOwnTable, where);
  } else if constexpr (has_fields<T>::value) {
    validate(v, placement == Placement::kInline ? where : key);
  }
  // bool, enums and strings: every value of the type is allowed.
}

// Checks every field against its declaration, then the struct's own rules;
// throws ModelError "where.key: must be > 0, got -1" for the first bad one.
template <class O>
void validate(const O& o, const std::string& where) {
  for_each_field<O>([&](const auto& f) {
    validate_value(o.*(f.member), join(where, path_of(f)), f.domain, f.length, f.placement, where);
  });
  if constexpr (has_check<O>::value) o.check(where);
}

template <class O>
std::string key_of(const std::string& where, const char* key) {
  std::string path;
  for_each_field<O>([&](const auto& f) {
    if (std::string(f.key) == key) path = path_of(f);
  });
  if (path.empty()) throw std::logic_error(std::string("key_of: no field '") + key + "'");
  return join(where, path);
}

}  // namespace options

using options::validate;

}  // namespace mobman
