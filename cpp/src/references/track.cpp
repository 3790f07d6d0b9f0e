#include "mobman/references/track.hpp"

#include <cmath>

namespace mobman {

Track::Track(const TrackOptions& options, const std::string& where) : opt_(options) { validate(opt_, where); }

Eigen::Vector3d Track::line(double x) const noexcept {
  const double s = x - opt_.straight_length;
  if (s <= 0.0) return Eigen::Vector3d::Zero();
  const double a = opt_.amplitude, k = opt_.wavenumber;
  return Eigen::Vector3d(a * std::sin(k * s), a * k * std::cos(k * s), -a * k * k * std::sin(k * s));
}

TrackSample Track::sample(double t) const noexcept {
  const double v = opt_.speed, x = v * t;
  const Eigen::Vector3d y = line(x);
  const double slope2 = 1.0 + y(1) * y(1);
  TrackSample s;
  s.pose = Eigen::Vector3d(x, y(0), std::atan(y(1)));
  s.speed = v * std::sqrt(slope2);
  s.yaw_rate = v * y(2) / slope2;  // d/dt atan(y'(V t))
  return s;
}

}  // namespace mobman
