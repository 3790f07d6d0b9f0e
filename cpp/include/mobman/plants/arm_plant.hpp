#pragma once
// The 7-joint arm as a Plant (control/interface.hpp):
//   state x = [q; qd] (7 + 7) [rad, rad/s], input u = demanded joint torques [N m],
//   M(q) qdd + C(q, qd) qd + g(q) = sat(u) - F(qd) + T_d(t)       (seed 3.52)
// integrated with the TRUE model: F the smooth joint friction (3.57) of the
// model (FrictionModel::kSmooth), T_d an optional disturbance
// T_d(t) = bias + amplitude * sin(2 pi f t) per joint, sat() the saturation
// at the model's peak torques (Table 2.2). Model mismatch is the
// controller's business (it holds its own, perturbed model).
// measure() returns q, qd plus optional zero-mean Gaussian noise (std per
// joint, a seeded generator inside the plant: deterministic runs).
// Channels: q, qd (the true state) [rad, rad/s]; tau (applied, saturated)
// and tau_demand (the input) [N m]; ee_position (flange origin, base frame) [m].
// Hot path: derivative / measure are noexcept and allocation-free.
#include <random>

#include "mobman/control/arm/joint_gains.hpp"
#include "mobman/dynamics/forward_dynamics.hpp"
#include "mobman/dynamics/friction.hpp"
#include "mobman/options.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

// T_d(t) = bias + amplitude sin(2 pi frequency t) per joint (zero: none).
struct ArmDisturbance {
  Vector7d bias = Vector7d::Zero();       // [N m]
  Vector7d amplitude = Vector7d::Zero();  // [N m]
  double frequency = 0.0;                 // [Hz]
  static auto fields() {
    using S = ArmDisturbance;
    using namespace options;
    return std::make_tuple(option("disturbance_bias", &S::bias, finite(), "constant joint torque disturbance [N m]"),
                           option("disturbance_amplitude", &S::amplitude, finite(),
                                  "amplitude of the sinusoidal disturbance [N m]"),
                           option("disturbance_frequency", &S::frequency, non_negative(),
                                  "frequency of the sinusoidal disturbance [Hz]"));
  }
};

// Zero-mean Gaussian measurement noise per joint (zero: none), from a seeded
// generator inside the plant: runs are deterministic.
struct ArmNoise {
  Vector7d position_std = Vector7d::Zero();  // [rad]
  Vector7d velocity_std = Vector7d::Zero();  // [rad/s]
  int seed = 1;
  static auto fields() {
    using S = ArmNoise;
    using namespace options;
    return std::make_tuple(option("position_std", &S::position_std, non_negative(), "joint position noise [rad]"),
                           option("velocity_std", &S::velocity_std, non_negative(), "joint rate noise [rad/s]"),
                           option("seed", &S::seed, between(0, 2147483647), "seed of the noise generator"));
  }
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

  void channels(sim::Log& log) const;
  void record(sim::LogRow& row, const State& x, const Input& u, double t) const noexcept;

 private:
  ArmModel model_;
  ArmDisturbance dist_;
  ArmNoise noise_;
  bool noisy_ = false;
  Vector7d peak_;
  mutable std::mt19937_64 rng_;
  mutable std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace mobman
