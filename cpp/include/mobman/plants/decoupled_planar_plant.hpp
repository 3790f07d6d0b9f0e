#pragma once
// The model the seed's adaptive design assumes (4.10)-(4.13): after the
// nonlinear feedback (4.8)-(4.9), three decoupled double integrators
//   m X'' = u_x,  m Y'' = u_y,  I theta'' = u_theta   (world frame).
// For a skid-steer vehicle this decoupling is not realisable (DESIGN.md
// errata 5: B(q) has rank 2 and (3.87) forbids free lateral motion); this
// plant is the seed's design as the seed assumes it ("seed" mode of the MRAC
// scenario). Mass and inertia may step at t_change (a payload put on board).
#include <Eigen/Core>
#include <limits>

namespace mobman {

struct PlanarInertia {
  double mass = 150.0;       // [kg]
  double yaw_inertia = 4.25; // [kg m^2]
};

class DecoupledPlanarPlant {
 public:
  using State = Eigen::Matrix<double, 6, 1>;  // [X, Y, theta, X', Y', theta'] world frame
  using Input = Eigen::Vector3d;              // [u_x, u_y, u_theta] [N, N, N m]
  using Measurement = State;                  // the seed measures the full state
  static constexpr int kPositions = 3;

  // Throws ModelError unless masses and inertias are finite and > 0.
  explicit DecoupledPlanarPlant(PlanarInertia before,
                                PlanarInertia after,
                                double t_change = std::numeric_limits<double>::infinity());

  const PlanarInertia& inertia_at(double t) const noexcept { return t < t_change_ ? before_ : after_; }

  State derivative(const State& x, const Input& u, double t) const noexcept {
    const PlanarInertia& p = inertia_at(t);
    State d;
    d << x.tail<3>(), u(0) / p.mass, u(1) / p.mass, u(2) / p.yaw_inertia;
    return d;
  }
  Measurement measure(const State& x) const noexcept { return x; }

 private:
  PlanarInertia before_, after_;
  double t_change_;
};

}  // namespace mobman
