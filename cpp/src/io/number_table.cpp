#include "mobman/io/number_table.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>

namespace mobman {
namespace {

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

}  // namespace

std::map<std::string, double> read_number_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(path + ": cannot open");
  std::map<std::string, double> out;
  std::string raw, section;
  for (int n = 1; std::getline(in, raw); ++n) {
    const std::string where = path + ":" + std::to_string(n);
    const std::string line = trim(raw.substr(0, raw.find('#')));
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']' || line.size() < 3) throw ModelError(where + ": malformed section header");
      section = trim(line.substr(1, line.size() - 2));
      continue;
    }
    const size_t eq = line.find('=');
    if (eq == std::string::npos) throw ModelError(where + ": expected 'key = number'");
    const std::string name = trim(line.substr(0, eq)), value = trim(line.substr(eq + 1));
    const std::string key = section.empty() || name.empty() ? name : section + "." + name;
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (key.empty() || value.empty() || *end != '\0' || !std::isfinite(v))
      throw ModelError(where + ": key '" + key + "' must be a finite number, got '" + value + "'");
    if (!out.emplace(key, v).second) throw ModelError(where + ": key '" + key + "' given twice");
  }
  return out;
}

BaseParams load_base_params(const std::string& path) {
  const std::map<std::string, double> values = read_number_table(path);
  try {
    return BaseParams::from_values(values);
  } catch (const ModelError& e) {
    throw ModelError(path + ": " + e.what());
  }
}

}  // namespace mobman
