#include "mobman/model/base_params.hpp"

#include <set>

namespace mobman {

void BaseParams::check(const std::string& where) const {
  const auto key = [&](const char* k) { return options::key_of<BaseParams>(where, k); };
  // a, b >= 0 each (the CoM may sit on an axle) and a + b > 0 (3.94 divides by it).
  if (!(rear_axle + front_axle > 0.0))
    options::refuse(key("front_axle"), "rear_axle + front_axle must be > 0, got " + format_value(rear_axle + front_axle));
  if (!(mu_longitudinal < mu_lateral))
    options::refuse(key("mu_longitudinal"), "must be < mu_lateral (rolling resistance below skid friction), got " +
                                                format_value(mu_longitudinal) + " >= " + format_value(mu_lateral));
  // K&P 2004: the ICR abscissa of a skid-steer vehicle lies within the wheelbase.
  if (!(x_icr >= -rear_axle && x_icr <= front_axle))
    options::refuse(key("x_icr"), "must be in [-rear_axle, front_axle] = [" + format_value(-rear_axle) + ", " +
                                      format_value(front_axle) + "], got " + format_value(x_icr));
  if (!(continuous_current <= peak_current))
    options::refuse(key("continuous_current"), "must be <= peak_current, got " + format_value(continuous_current) +
                                                   " > " + format_value(peak_current));
}

BaseParams BaseParams::from_values(const std::map<std::string, double>& values) {
  std::set<std::string> declared;
  std::string allowed;
  options::for_each_field<BaseParams>([&](const auto& f) {
    declared.insert(options::path_of(f));
    allowed += (allowed.empty() ? "" : ", ") + options::path_of(f);
  });
  for (const auto& [k, _] : values)
    if (!declared.count(k)) options::refuse(k, "unknown key; allowed: " + allowed);
  BaseParams p;
  options::for_each_field<BaseParams>([&](const auto& f) {
    const auto it = values.find(options::path_of(f));
    if (it == values.end()) options::refuse(options::path_of(f), "missing");
    p.*(f.member) = it->second;
  });
  p.validate();
  return p;
}

void BaseParams::validate(const std::string& where) const { options::validate(*this, where); }

}  // namespace mobman
