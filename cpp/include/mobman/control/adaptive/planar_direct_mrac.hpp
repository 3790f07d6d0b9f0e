#pragma once
// The direct form of the seed's adaptive tracking controller for the
// decoupled planar model (4.11)-(4.13): one DirectMrac per state x, y, theta
// (control/adaptive/direct_mrac.hpp), the x and y laws with the mass priors, the theta
// law with the inertia priors. Each axis adapts its own controller parameters
// from its own tracking error: there is no shared mass estimate (the masses
// below are the ones each axis's parameters imply). A ContinuousController
// (sim/closed_loop.hpp) for DecoupledPlanarPlant, tracking a
// BaseTrajectory; the counterpart of PlanarMrac (the indirect form).
//
// Controller state: [axis x (12), axis y (12), axis theta (12)].
#include <Eigen/Core>

#include "mobman/references/base_trajectory.hpp"
#include "mobman/plants/decoupled_planar_plant.hpp"
#include "mobman/control/adaptive/direct_mrac.hpp"
#include "mobman/control/adaptive/planar_adaptive.hpp"

namespace mobman {

struct PlanarDirectMracOptions {
  // model, lambda, spr_pole, parametrization, box_margin, sigma, dead_zone
  // and gamma of both: the mass axes (x, y; mass_* priors in kg) and the
  // yaw axis (the inertia priors in kg m^2 in mass_*).
  DirectMracOptions mass, inertia;
  // Exact tracking: r = W_m^{-1} q_d (as PlanarMracOptions::prefilter).
  bool prefilter = false;
  static auto fields() {
    using S = PlanarDirectMracOptions;
    using namespace options;
    return std::make_tuple(option("mass", &S::mass, "the x and y axes' law (priors of the mass)"),
                           option("inertia", &S::inertia, "the theta axis' law (priors of the yaw inertia)"),
                           option("prefilter", &S::prefilter, "r = W_m^-1 q_d (exact tracking) instead of r = q_d"));
  }
};

class PlanarDirectMrac : public PlanarAdaptiveAxes {
 public:
  static constexpr int kAxisStates = DirectMrac::kStates;
  using State = Eigen::Matrix<double, 3 * kAxisStates, 1>;
  using Parameters = Eigen::Matrix<double, 12, 1>;  // theta of x, y, theta axes

  // Validates the options (ModelError naming the field); the two axes must
  // share the reference model.
  explicit PlanarDirectMrac(const PlanarDirectMracOptions& options);

  State initial_state() const noexcept;
  // Implied [m of the x law, m of the y law, I of the theta law].
  Eigen::Vector3d estimates(const State& xc) const noexcept;
  Eigen::Vector2d mass_estimates(const State& xc) const noexcept { return estimates(xc).head<2>(); }
  Parameters parameters(const State& xc) const noexcept;
  // Model outputs y_m of the three axes.
  Eigen::Vector3d model_output(const State& xc) const noexcept;

  Input output(const State& xc, const Measurement& y, const BaseReferenceSample& r, double t) const noexcept;
  State derivative(const State& xc, const Measurement& y, const Input& u, const BaseReferenceSample& r,
                   double t) const noexcept;
  State constrain(const State& xc) const noexcept;

  void set_frozen(bool frozen) noexcept;
  const DirectMrac& axis(int i) const noexcept { return i < 2 ? mass_ : inertia_; }

  // reference_input, estimates, mass_estimates (control/adaptive/planar_adaptive.hpp),
  // parameters (12: theta1, theta2, theta3, c0 of x, y, theta), model_output (y_m of x, y, theta).
  void channels(sim::Log& log) const {
    axis_channels(log);
    log.add({{"parameters", 12}, {"model_output", 3}});
  }
  void record(sim::LogRow& row, const State& xc, const BaseReferenceSample& r) const noexcept {
    record_axes(row, r, estimates(xc), mass_estimates(xc));
    row.put(parameters(xc), model_output(xc));
  }

 private:
  PlanarDirectMracOptions opt_;
  DirectMrac mass_, inertia_;
};

}  // namespace mobman
