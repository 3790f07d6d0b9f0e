#pragma once
// Perturbed copies of an ArmModel: the controller's model in a model-mismatch
// experiment (experiments/arm_tracking.hpp), or the plant with another friction
// smoothing. Configuration time only (allocates, throws ModelError).
#include "mobman/model/arm_model.hpp"
#include "mobman/options.hpp"

namespace mobman {

struct ModelScaling {
  double mass = 1.0;      // every link mass x mass (the inertia tensors scale with it: same shape)
  double inertia = 1.0;   // every inertia tensor about its CoM x inertia (on top of mass)
  double friction = 1.0;  // viscous, Coulomb and static friction coefficients x friction
  static auto fields() {
    using S = ModelScaling;
    using namespace options;
    return std::make_tuple(option("mass_scale", &S::mass, positive(), "link masses (and inertias with them) x this"),
                           option("inertia_scale", &S::inertia, positive(), "inertia tensors about the CoM x this"),
                           option("friction_scale", &S::friction, non_negative(), "joint friction coefficients x this"));
  }
};

// The model with the scalings applied (all must be finite and > 0, friction
// >= 0; the error names `where`.mass_scale / .inertia_scale / .friction_scale).
ArmModel scaled_model(const ArmModel& model, const ModelScaling& s, const char* where = "model");

// The model with every joint's smooth-friction velocity delta (tanh(qd/delta),
// dynamics/friction.hpp) set to `delta` > 0 [rad/s].
ArmModel with_friction_smoothing(const ArmModel& model, double delta, const char* where = "plant");

}  // namespace mobman
