#pragma once
// Reader of the flat TOML subset used by the vehicle data files
// (python/mobman/data/rmp400.toml): `[section]` headers, `key = number`
// lines and `#` comments. Keys are returned with their section,
// "section.key" (as the declarations of BaseParams name them); a key given twice, a value that
// is not a number, or any other TOML construct is refused with the file, the
// line number and the key. Python reads the same files with tomllib.
#include <map>
#include <string>

#include "mobman/model/base_params.hpp"

namespace mobman {

std::map<std::string, double> read_number_table(const std::string& path);

// BaseParams from such a file (BaseParams::from_values on its keys; errors start with the path).
BaseParams load_base_params(const std::string& path);

}  // namespace mobman
