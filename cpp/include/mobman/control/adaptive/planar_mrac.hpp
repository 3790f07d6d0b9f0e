#pragma once
// The seed's adaptive tracking controller (4.2)-(4.7), (4.27)-(4.32) for the
// decoupled planar model (4.11)-(4.13): one indirect MRAC per state x, y,
// theta, the masses estimated from x and from y (m1, m2) and the yaw inertia
// from theta, each by a normalised gradient estimator with projection
// (corrected: DESIGN.md errata 2-4). A ContinuousController
// (sim/closed_loop.hpp) for DecoupledPlanarPlant, tracking a
// BaseTrajectory.
//
// Controller state: [filters of x (6), of y (6), of theta (6), m1_hat, m2_hat, I_hat].
#include <Eigen/Core>

#include "mobman/references/base_trajectory.hpp"
#include "mobman/plants/decoupled_planar_plant.hpp"
#include "mobman/control/adaptive/gradient_estimator.hpp"
#include "mobman/control/adaptive/indirect_mrac.hpp"

namespace mobman {

// How the mass is estimated from the x and y axes.
enum class MassEstimation {
  kAverage,   // seed (text after 4.29): m1_hat from x, m2_hat from y, both laws use their mean
  kSeparate,  // each axis uses its own estimate
  kJoint,     // one estimate from both axes' parametric models at once (z = [z1, z2] = m [phi1, phi2]):
              // an axis without excitation then cannot hold the estimate back
};

struct PlanarMracOptions {
  ReferenceModel model{10.0, 0.707};  // (4.1)
  double lambda = 1.0;                // Lambda(s) = s + lambda of the control law (4.2)
  double filter_pole = 1.0;           // (s + lf)^2 of the parametric model (4.20)
  GradientEstimatorOptions mass;      // for m1 and m2 (one parameter)
  GradientEstimatorOptions inertia;   // for I (one parameter)
  MassEstimation mass_estimation = MassEstimation::kAverage;
  // Exact tracking: r = W_m^{-1} q_d from the trajectory's derivatives, so
  // that the model output (not only the plant) equals q_d; the seed uses r = q_d.
  bool prefilter = false;
};

class PlanarMrac {
 public:
  static constexpr int kFilterStates = IndirectMrac::kStates;
  using State = Eigen::Matrix<double, 3 * kFilterStates + 3, 1>;
  using Input = DecoupledPlanarPlant::Input;
  using Measurement = DecoupledPlanarPlant::Measurement;

  // Validates the options (ModelError naming the field).
  explicit PlanarMrac(const PlanarMracOptions& options);

  // Filters at rest, estimates at their initial values.
  State initial_state() const noexcept;
  // Estimates [m_hat used by the x law, m_hat used by the y law, I_hat].
  Eigen::Vector3d estimates(const State& xc) const noexcept;
  // The raw mass estimates [m1_hat, m2_hat] of the x and y axes.
  Eigen::Vector2d mass_estimates(const State& xc) const noexcept { return xc.segment<2>(3 * kFilterStates); }
  // The reference input r of each axis at a trajectory sample.
  Eigen::Vector3d reference_input(const BaseReferenceSample& r) const noexcept;

  Input output(const State& xc, const Measurement& y, const BaseReferenceSample& r, double t) const noexcept;
  State derivative(const State& xc, const Measurement& y, const Input& u, const BaseReferenceSample& r,
                   double t) const noexcept;
  State constrain(const State& xc) const noexcept;

  // Freezes (or releases) all three estimators.
  void set_frozen(bool frozen) noexcept;
  const IndirectMrac& axis() const noexcept { return mrac_; }

 private:
  PlanarMracOptions opt_;
  IndirectMrac mrac_;
  GradientEstimator mass_, inertia_;
};

}  // namespace mobman
