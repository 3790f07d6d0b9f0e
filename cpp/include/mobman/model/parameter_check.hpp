#pragma once
// Checks of a function's or constructor's parameter (not a field of an
// options struct) against a domain, with the message validate() gives a
// field: "track: must be > 0, got -1" (ModelError). Where an options struct
// declares the same quantity, its declaration is read (declared_domain), so
// that the domain is written once.
#include <cstring>
#include <stdexcept>
#include <string>

#include "mobman/options.hpp"

namespace mobman {

// The domain that O::fields() declares for `key`.
template <class O>
options::Domain declared_domain(const char* key) {
  const options::Domain* found = nullptr;
  static const auto fields = O::fields();
  std::apply([&](const auto&... f) { ((std::strcmp(f.key, key) == 0 ? (found = &f.domain, 0) : 0), ...); }, fields);
  if (!found) throw std::logic_error(std::string("declared_domain: no field '") + key + "'");
  return *found;
}

// ModelError "name: must be <domain>, got v" unless d contains v.
inline void require_in(double v, const std::string& name, const options::Domain& d) {
  options::validate_value(v, name, d, {}, options::Placement::kOwnTable, "");
}

// The same against the domain O declares for `key`.
template <class O>
void require_declared(double v, const std::string& name, const char* key) {
  require_in(v, name, declared_domain<O>(key));
}

}  // namespace mobman
