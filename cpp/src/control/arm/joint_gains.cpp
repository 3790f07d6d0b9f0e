#include "mobman/control/arm/joint_gains.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "mobman/options.hpp"

namespace mobman {

JointGains JointGains::from_frequency(const Vector7d& w, const Vector7d& zeta, const char* where) {
  for (int i = 0; i < 7; ++i) {
    if (!(std::isfinite(w(i)) && w(i) > 0))
      throw ModelError(std::string(where) + ".natural_frequency[" + std::to_string(i) + "]: must be finite and > 0 rad/s, got " +
                       std::to_string(w(i)));
    if (!(std::isfinite(zeta(i)) && zeta(i) > 0))
      throw ModelError(std::string(where) + ".damping[" + std::to_string(i) + "]: must be finite and > 0, got " +
                       std::to_string(zeta(i)));
  }
  JointGains g;
  g.kp = w.cwiseProduct(w);
  g.kd = 2.0 * zeta.cwiseProduct(w);
  return g;
}

void JointGains::check(const std::string& where) const {
  for (const auto& [key, v] : {std::pair<const char*, const Vector7d&>{"kp", kp}, {"kd", kd}})
    options::validate_value(v, options::join(where, key), options::positive(), {}, options::Placement::kOwnTable, "");
}

void require_seven_joints(const ArmModel& model, const char* who) {
  if (model.dof() != 7)
    throw ModelError(std::string(who) + ": needs a 7-joint arm, got " + std::to_string(model.dof()) + " joints");
}

}  // namespace mobman
