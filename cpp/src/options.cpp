#include "mobman/options.hpp"

namespace mobman::options {

std::string Domain::text() const {
  const bool has_lower = std::isfinite(lower), has_upper = std::isfinite(upper);
  std::string s;
  if (has_lower && has_upper)
    s = "in " + std::string(lower_open ? "(" : "[") + format_value(lower) + ", " + format_value(upper) +
        (upper_open ? ")" : "]");
  else if (has_lower)
    s = std::string(lower_open ? "> " : ">= ") + format_value(lower);
  else if (has_upper)
    s = std::string(upper_open ? "< " : "<= ") + format_value(upper);
  else
    s = "finite";
  return infinite ? s + " (or +-inf)" : s;
}

void refuse(const std::string& key, const std::string& what) { throw ModelError(key + ": " + what); }

}  // namespace mobman::options
