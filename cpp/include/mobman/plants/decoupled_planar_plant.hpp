#pragma once
// The model the seed's adaptive design assumes (4.10)-(4.13): after the
// nonlinear feedback (4.8)-(4.9), three decoupled double integrators
//   m X'' = u_x,  m Y'' = u_y,  I theta'' = u_theta   (world frame).
// For a skid-steer vehicle this decoupling is not realisable
// (docs/seed-errata.md: B(q) has rank 2 and (3.87) forbids free lateral
// motion); this plant is the seed's design as the seed assumes it ("seed"
// design of the MRAC scenario). Mass and inertia may step when a payload is
// put on board (plants/payload.hpp).
// Channels: pose, velocity (world) [m, rad; m/s, rad/s]; input [N, N, N m];
// mass [kg] and yaw_inertia [kg m^2] at t.
#include <Eigen/Core>
#include <optional>

#include "mobman/options.hpp"
#include "mobman/plants/payload.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

struct PlanarPlantOptions {
  double mass = kUnset;         // m [kg]
  double yaw_inertia = kUnset;  // I [kg m^2]
  std::optional<Payload> payload;
  static auto fields() {
    using S = PlanarPlantOptions;
    using namespace options;
    return std::make_tuple(option("mass", &S::mass, positive(), "m [kg]"),
                           option("yaw_inertia", &S::yaw_inertia, positive(), "I [kg m^2]"),
                           option("payload", &S::payload, "a payload put on board (absent: none)"));
  }
};

class DecoupledPlanarPlant {
 public:
  using State = Eigen::Matrix<double, 6, 1>;  // [X, Y, theta, X', Y', theta'] world frame
  using Input = Eigen::Vector3d;              // [u_x, u_y, u_theta] [N, N, N m]
  using Measurement = State;                  // the seed measures the full state
  static constexpr int kPositions = 3;

  // Validates the options (ModelError naming plant.<key>).
  explicit DecoupledPlanarPlant(const PlanarPlantOptions& options);

  double mass_at(double t) const noexcept { return t < t_change_ ? options_.mass : options_.payload->mass; }
  double yaw_inertia_at(double t) const noexcept {
    return t < t_change_ ? options_.yaw_inertia : options_.payload->yaw_inertia;
  }

  State derivative(const State& x, const Input& u, double t) const noexcept {
    State d;
    const double m = mass_at(t);
    d << x.tail<3>(), u(0) / m, u(1) / m, u(2) / yaw_inertia_at(t);
    return d;
  }
  Measurement measure(const State& x) const noexcept { return x; }

  void channels(sim::Log& log) const;
  void record(sim::LogRow& row, const State& x, const Input& u, double t) const noexcept;

 private:
  PlanarPlantOptions options_;
  double t_change_;  // the payload's time (infinity: none)
};

}  // namespace mobman
