#pragma once
// The 7-joint arm as a Plant of the simulation loop (sim/loop.hpp):
//   state x = [q; qd] (7 + 7) [rad, rad/s], input u = demanded joint torques [N m],
//   M(q) qdd + C(q, qd) qd + g(q) = sat(u) - F(qd) + T_d(t)       (seed 3.52)
// integrated with the TRUE model: F the smooth joint friction (3.57) of the
// model (FrictionModel::kSmooth), T_d an optional disturbance
// T_d(t) = bias + amplitude * sin(2 pi f t) per joint, sat() the saturation
// at the model's peak torques (Table 2.2). Model mismatch is the
// controller's business (it holds its own, perturbed model).
// measure() returns q, qd plus optional zero-mean Gaussian noise (std per
// joint, a seeded generator inside the plant: deterministic runs).
// Hot path: derivative / measure are noexcept and allocation-free.
#include <random>

#include "mobman/control/arm/joint_gains.hpp"
#include "mobman/dynamics/forward_dynamics.hpp"
#include "mobman/dynamics/friction.hpp"

namespace mobman::sim {

struct ArmDisturbance {
  Vector7d bias = Vector7d::Zero();       // [N m]
  Vector7d amplitude = Vector7d::Zero();  // [N m]
  double frequency = 0.0;                 // [Hz]
};

struct ArmNoise {
  Vector7d position_std = Vector7d::Zero();  // [rad]
  Vector7d velocity_std = Vector7d::Zero();  // [rad/s]
  unsigned seed = 1;
};

class ArmPlant {
 public:
  using State = Eigen::Matrix<double, 14, 1>;
  using Input = Vector7d;
  using Measurement = ArmMeasurement;
  static constexpr int kPositions = 7;

  // Keeps a copy of `model`; throws ModelError on a model without 7 joints or
  // non-finite / negative disturbance and noise settings.
  explicit ArmPlant(ArmModel model, const ArmDisturbance& disturbance = {}, const ArmNoise& noise = {});

  static State state(const Vector7d& q, const Vector7d& qd) noexcept {
    State x;
    x << q, qd;
    return x;
  }

  // Torques that act on the joints for a demand u: clamped to +-peak.
  Vector7d applied(const Input& u) const noexcept { return u.cwiseMax(-peak_).cwiseMin(peak_); }
  Vector7d disturbance(double t) const noexcept;

  State derivative(const State& x, const Input& u, double t) const noexcept;
  Measurement measure(const State& x) const noexcept;

  const ArmModel& model() const noexcept { return model_; }
  const Vector7d& peak_torques() const noexcept { return peak_; }

 private:
  ArmModel model_;
  ArmDisturbance dist_;
  ArmNoise noise_;
  bool noisy_ = false;
  Vector7d peak_;
  mutable std::mt19937_64 rng_;
  mutable std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace mobman::sim
