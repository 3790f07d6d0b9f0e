#include "mobman/model/model_scaling.hpp"

#include <cmath>
#include <string>

namespace mobman {
namespace {

void require_positive(double v, const std::string& field, bool allow_zero) {
  if (!std::isfinite(v) || v < 0 || (!allow_zero && v == 0))
    throw ModelError(field + ": must be finite and " + (allow_zero ? ">= 0" : "> 0") + ", got " + std::to_string(v));
}

ArmModel rebuild(const ArmModel& model, std::vector<Joint> joints) {
  return ArmModel(model.name(), model.base_link(), model.tip_link(), std::move(joints), model.tip_placement(),
                  model.extraction());
}

}  // namespace

ArmModel scaled_model(const ArmModel& model, const ModelScaling& s, const char* where) {
  validate(s, where);
  std::vector<Joint> joints = model.joints();
  for (Joint& j : joints) {
    j.link.mass *= s.mass;
    j.link.inertia *= s.mass * s.inertia;
    j.friction.viscous *= s.friction;
    j.friction.coulomb *= s.friction;
    j.friction.static_friction *= s.friction;
  }
  return rebuild(model, std::move(joints));
}

ArmModel with_friction_smoothing(const ArmModel& model, double delta, const char* where) {
  require_positive(delta, std::string(where) + ".friction_smoothing_velocity", false);
  std::vector<Joint> joints = model.joints();
  for (Joint& j : joints) j.friction.smoothing_velocity = delta;
  return rebuild(model, std::move(joints));
}

}  // namespace mobman
