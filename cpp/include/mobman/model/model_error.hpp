#pragma once
// The one error of configuration time: thrown when a model, parameter set or
// setting is invalid, with a message that names the field, the value and the
// allowed range. Python sees it as ValueError (mobman.ModelError).
#include <sstream>
#include <stdexcept>
#include <string>

namespace mobman {

class ModelError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A number as it appears in those messages (10 significant digits).
inline std::string format_value(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace mobman
