#pragma once
// The traction experiments' track (docs/traction.md): a straight of
// `straight_length` along world x from the origin, then the seed's sine
// (Fig 3.24) y = A sin(k (x - straight_length)), driven at `speed` along x.
// The centre line is a graph y(x), so the road map can say which side of it
// a point is (plants/road_map.hpp). Sample: the pose on the line at x = V t,
// its speed along the line and its yaw rate, all analytic.
#include <Eigen/Core>
#include <string>

#include "mobman/options.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

struct TrackOptions {
  double speed = kUnset;            // V along world x [m/s]
  double straight_length = kUnset;  // [m] before the sine
  double amplitude = kUnset;        // A [m] (0: a straight line)
  double wavenumber = kUnset;       // k [rad/m]
  static auto fields() {
    using S = TrackOptions;
    using namespace options;
    return std::make_tuple(option("speed", &S::speed, positive(), "V along world x [m/s]"),
                           option("straight_length", &S::straight_length, non_negative(), "straight before the sine [m]"),
                           option("amplitude", &S::amplitude, non_negative(), "A of the sine [m]"),
                           option("wavenumber", &S::wavenumber, non_negative(), "k of the sine [rad/m]"));
  }
};

struct TrackSample {
  Eigen::Vector3d pose;  // world [X, Y, heading] on the line [m, m, rad]
  double speed = 0.0;    // along the line [m/s]
  double yaw_rate = 0.0; // [rad/s]
};

class Track {
 public:
  using Sample = TrackSample;
  // Validates (ModelError naming where.<key>).
  explicit Track(const TrackOptions& options, const std::string& where = "track");
  const TrackOptions& options() const noexcept { return opt_; }

  // y(x), y'(x), y''(x) of the centre line.
  Eigen::Vector3d line(double x) const noexcept;
  Sample sample(double t) const noexcept;

  void channels(sim::Log& log) const { log.add({{"pose_d", 3}, {"speed_d", 1}}); }
  void record(sim::LogRow& row, const Sample& s) const noexcept { row.put(s.pose, s.speed); }

 private:
  TrackOptions opt_;
};

}  // namespace mobman
