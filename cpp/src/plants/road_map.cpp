#include "mobman/plants/road_map.hpp"

#include "mobman/model/model_error.hpp"

namespace mobman {

void RoadMapOptions::check(const std::string& where) const {
  const auto key = [&](const char* k) { return options::join(where, k); };
  if (phase_scales.size() != phase_times.size())
    throw ModelError(key("phase_scales") + ": needs as many entries as phase_times (" +
                     std::to_string(phase_times.size()) + "), got " + std::to_string(phase_scales.size()));
  if (phase_times(0) != 0.0) throw ModelError(key("phase_times") + ": the first must be 0, got " + format_value(phase_times(0)));
  for (int i = 1; i < phase_times.size(); ++i)
    if (!(phase_times(i) > phase_times(i - 1)))
      throw ModelError(key("phase_times") + ": entry " + std::to_string(i) + " must be > the one before, got " +
                       format_value(phase_times(i)));
  if (!(left_x_min < left_x_max))
    throw ModelError(key("left_x_min") + ": must be < left_x_max = " + format_value(left_x_max) + ", got " +
                     format_value(left_x_min));
}

RoadMap::RoadMap(const RoadMapOptions& options, const TrackOptions& track, const std::string& where)
    : opt_((validate(options, where), options)), track_(track) {}

bool RoadMap::in_left_region(double x, double y, double t) const noexcept {
  return t >= opt_.left_time && x >= opt_.left_x_min && x <= opt_.left_x_max && y > track_.line(x)(0);
}

double RoadMap::scale(double x, double y, double t) const noexcept {
  if (in_left_region(x, y, t)) return opt_.left_scale;
  int i = 0;
  while (i + 1 < opt_.phase_times.size() && t >= opt_.phase_times(i + 1)) ++i;
  return opt_.phase_scales(i);
}

}  // namespace mobman
