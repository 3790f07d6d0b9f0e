#pragma once
// The road's friction over space and time, as a scale of the tyre's curve:
// F = s(x, y, t) F_tyre (Pacejka's friction scaling factor lambda_mu applied
// to the whole curve; docs/traction.md). Phases in time (the single wheel's
// dry, wet, icy) and a region left of the track's centre line (the seed's
// split-mu: the left wheels on ice from left_time, for x in [left_x_min,
// left_x_max]). Construction validates; scale() is noexcept.
#include <limits>
#include <string>

#include "mobman/fwd.hpp"
#include "mobman/options.hpp"
#include "mobman/references/track.hpp"

namespace mobman {

struct RoadMapOptions {
  ParameterVector phase_times;   // start of each phase [s], increasing, the first 0
  ParameterVector phase_scales;  // s of each phase, > 0
  double left_scale = kUnset;    // s left of the track's centre line, > 0
  double left_time = kUnset;     // from when [s] (+inf: never)
  double left_x_min = kUnset, left_x_max = kUnset;  // where along x [m] (+-inf: everywhere)
  static auto fields() {
    using S = RoadMapOptions;
    using namespace options;
    return std::make_tuple(
        option("phase_times", &S::phase_times, length(1, 8), non_negative(), "start of each phase [s], the first 0"),
        option("phase_scales", &S::phase_scales, length(1, 8), positive(), "friction scale of each phase (> 0)"),
        option("left_scale", &S::left_scale, positive(), "friction scale left of the track (> 0)"),
        option("left_time", &S::left_time, extended(non_negative()), "from when the left region holds [s] (inf: never)"),
        option("left_x_min", &S::left_x_min, extended(finite()), "left region: from x [m]"),
        option("left_x_max", &S::left_x_max, extended(finite()), "left region: to x [m]"));
  }
  // Same lengths, increasing times from 0, left_x_min < left_x_max.
  void check(const std::string& where) const;
};

class RoadMap {
 public:
  // Validates (ModelError naming where.<key>).
  RoadMap(const RoadMapOptions& options, const TrackOptions& track, const std::string& where = "road");
  const RoadMapOptions& options() const noexcept { return opt_; }
  const Track& track() const noexcept { return track_; }
  // s at the world point (x, y) at time t.
  double scale(double x, double y, double t) const noexcept;
  // Whether (x, y) at t is in the left region.
  bool in_left_region(double x, double y, double t) const noexcept;

 private:
  RoadMapOptions opt_;
  Track track_;
};

}  // namespace mobman
