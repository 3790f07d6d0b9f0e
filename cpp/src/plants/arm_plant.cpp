#include "mobman/plants/arm_plant.hpp"

#include "mobman/kinematics/forward_kinematics.hpp"

#include <cmath>
#include <string>

namespace mobman {

ArmPlant::ArmPlant(ArmModel model, const ArmDisturbance& disturbance, const ArmNoise& noise)
    : model_(std::move(model)), dist_(disturbance), noise_(noise), rng_(static_cast<unsigned>(noise.seed)) {
  require_seven_joints(model_, "ArmPlant");
  validate(dist_, "plant");
  validate(noise_, "noise");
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

void ArmPlant::channels(sim::Log& log) const {
  log.add({{"q", 7}, {"qd", 7}, {"tau", 7}, {"tau_demand", 7}, {"ee_position", 3}});
}

void ArmPlant::record(sim::LogRow& row, const State& x, const Input& u, double /*t*/) const noexcept {
  row.put(x.head<7>(), x.tail<7>(), applied(u), u, forward_kinematics(model_, x.head<7>()).p);
}

}  // namespace mobman
