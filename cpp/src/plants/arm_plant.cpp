#include "mobman/plants/arm_plant.hpp"

#include <cmath>
#include <string>

namespace mobman::sim {

ArmPlant::ArmPlant(ArmModel model, const ArmDisturbance& disturbance, const ArmNoise& noise)
    : model_(std::move(model)), dist_(disturbance), noise_(noise), rng_(noise.seed) {
  require_seven_joints(model_, "ArmPlant");
  if (!dist_.bias.allFinite() || !dist_.amplitude.allFinite())
    throw ModelError("plant.disturbance_bias / disturbance_amplitude: must be finite");
  if (!(std::isfinite(dist_.frequency) && dist_.frequency >= 0))
    throw ModelError("plant.disturbance_frequency: must be finite and >= 0 Hz, got " + std::to_string(dist_.frequency));
  for (const Vector7d* s : {&noise_.position_std, &noise_.velocity_std})
    if (!s->allFinite() || (s->array() < 0).any())
      throw ModelError("noise.position_std / velocity_std: must be finite and >= 0");
  noisy_ = (noise_.position_std.array() > 0).any() || (noise_.velocity_std.array() > 0).any();
  peak_ = model_.torque_limits();
}

Vector7d ArmPlant::disturbance(double t) const noexcept {
  return dist_.bias + dist_.amplitude * std::sin(2.0 * M_PI * dist_.frequency * t);
}

ArmPlant::State ArmPlant::derivative(const State& x, const Input& u, double t) const noexcept {
  const Eigen::Ref<const Eigen::VectorXd> q = x.head<7>(), qd = x.tail<7>();
  VectorJ F, qdd;
  friction(model_, qd, F, FrictionModel::kSmooth);
  const Vector7d tau = applied(u) - Vector7d(F) + disturbance(t);
  forward_dynamics(model_, q, qd, tau, qdd);
  State dx;
  dx << x.tail<7>(), qdd;
  return dx;
}

ArmMeasurement ArmPlant::measure(const State& x) const noexcept {
  ArmMeasurement y{x.head<7>(), x.tail<7>()};
  if (noisy_)
    for (int i = 0; i < 7; ++i) {
      y.q(i) += noise_.position_std(i) * normal_(rng_);
      y.qd(i) += noise_.velocity_std(i) * normal_(rng_);
    }
  return y;
}

}  // namespace mobman::sim
