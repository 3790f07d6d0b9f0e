#pragma once
// Internal: what the URDF and MJCF writers (io/urdf.hpp, io/mjcf.hpp) share:
// numbers written so that reading them gives the same double back, and
// attribute values escaped for XML.
#include <sstream>
#include <string>

#include <Eigen/Core>

namespace mobman::xml {

// 17 significant digits: enough for every double to round-trip.
inline std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// (+ 0.0 turns -0 into 0.)
inline std::string vec(const Eigen::Vector3d& v) {
  return num(v.x() + 0.0) + " " + num(v.y() + 0.0) + " " + num(v.z() + 0.0);
}

// An attribute value: the characters XML reserves, escaped (names are
// validate_name's: UTF-8 without control characters, so nothing else needs it).
inline std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace mobman::xml
