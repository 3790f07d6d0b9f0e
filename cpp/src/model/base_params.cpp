#include "mobman/model/base_params.hpp"

#include <cmath>
#include <sstream>

namespace mobman {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw ModelError("base parameter '" + key + "': " + what);
}

}  // namespace

const std::map<std::string, double BaseParams::*>& BaseParams::fields() {
  static const std::map<std::string, double BaseParams::*> f = {
      {"mass", &BaseParams::mass},
      {"yaw_inertia", &BaseParams::yaw_inertia},
      {"wheel_radius", &BaseParams::wheel_radius},
      {"half_track", &BaseParams::half_track},
      {"rear_axle", &BaseParams::rear_axle},
      {"front_axle", &BaseParams::front_axle},
      {"gravity", &BaseParams::gravity},
      {"mu_lateral", &BaseParams::mu_lateral},
      {"mu_longitudinal", &BaseParams::mu_longitudinal},
      {"smooth_sign_gain", &BaseParams::smooth_sign_gain},
      {"x_icr", &BaseParams::x_icr},
      {"torque_constant", &BaseParams::torque_constant},
      {"back_emf_constant", &BaseParams::back_emf_constant},
      {"gear_ratio", &BaseParams::gear_ratio},
      {"armature_resistance", &BaseParams::armature_resistance},
      {"armature_inductance", &BaseParams::armature_inductance},
      {"peak_current", &BaseParams::peak_current},
      {"continuous_current", &BaseParams::continuous_current},
      {"peak_current_time", &BaseParams::peak_current_time},
      {"battery_voltage", &BaseParams::battery_voltage},
  };
  return f;
}

BaseParams BaseParams::from_values(const std::map<std::string, double>& values) {
  const auto& f = fields();
  std::string allowed;
  for (const auto& [k, _] : f) allowed += (allowed.empty() ? "" : ", ") + k;
  for (const auto& [k, _] : values)
    if (!f.count(k)) fail(k, "unknown key; allowed: " + allowed);
  BaseParams p;
  for (const auto& [k, member] : f) {
    const auto it = values.find(k);
    if (it == values.end()) fail(k, "missing");
    p.*member = it->second;
  }
  p.validate();
  return p;
}

void BaseParams::validate() const {
  for (const auto& [k, member] : fields())
    if (!std::isfinite(this->*member)) fail(k, "must be finite, got " + format_value(this->*member));
  const std::pair<const char*, double> positive[] = {
      {"mass", mass}, {"yaw_inertia", yaw_inertia}, {"wheel_radius", wheel_radius},
      {"half_track", half_track}, {"gravity", gravity}, {"mu_lateral", mu_lateral},
      {"smooth_sign_gain", smooth_sign_gain}, {"torque_constant", torque_constant},
      {"back_emf_constant", back_emf_constant}, {"gear_ratio", gear_ratio},
      {"armature_resistance", armature_resistance}, {"armature_inductance", armature_inductance},
      {"peak_current", peak_current}, {"continuous_current", continuous_current},
      {"peak_current_time", peak_current_time}, {"battery_voltage", battery_voltage}};
  for (const auto& [k, v] : positive)
    if (!(v > 0.0)) fail(k, "must be > 0, got " + format_value(v));
  // a, b >= 0 each (the CoM may sit on an axle) and a + b > 0 (3.94 divides by it).
  if (!(rear_axle >= 0.0)) fail("rear_axle", "must be >= 0, got " + format_value(rear_axle));
  if (!(front_axle >= 0.0)) fail("front_axle", "must be >= 0, got " + format_value(front_axle));
  if (!(rear_axle + front_axle > 0.0))
    fail("front_axle", "rear_axle + front_axle must be > 0, got " + format_value(rear_axle + front_axle));
  if (!(mu_longitudinal >= 0.0)) fail("mu_longitudinal", "must be >= 0, got " + format_value(mu_longitudinal));
  if (!(mu_longitudinal < mu_lateral))
    fail("mu_longitudinal", "must be < mu_lateral (rolling resistance below skid friction), got " +
                                format_value(mu_longitudinal) + " >= " + format_value(mu_lateral));
  // K&P 2004: the ICR abscissa of a skid-steer vehicle lies within the wheelbase.
  if (!(x_icr >= -rear_axle && x_icr <= front_axle))
    fail("x_icr", "must be in [-rear_axle, front_axle] = [" + format_value(-rear_axle) + ", " + format_value(front_axle) +
                      "], got " + format_value(x_icr));
  if (!(continuous_current <= peak_current))
    fail("continuous_current", "must be <= peak_current, got " + format_value(continuous_current) + " > " +
                                   format_value(peak_current));
}

}  // namespace mobman
