#pragma once
// The seed's MRAC experiment (chapter 5, Figs 5.1-5.5): the decoupled planar
// model the seed assumes (plants/decoupled_planar_plant.hpp) with a
// continuous-time adaptive controller integrated alongside -- the indirect
// form (PlanarMrac) or the direct form (PlanarDirectMrac) -- tracking a base
// trajectory; and the step response of x with the adaptation frozen (Fig
// 5.5). PlanarMracRunOptions is the configuration (python/mobman/data/mrac.toml).
#include "mobman/control/adaptive/planar_direct_mrac.hpp"
#include "mobman/control/adaptive/planar_mrac.hpp"
#include "mobman/experiments/base_mrac.hpp"
#include "mobman/options.hpp"
#include "mobman/plants/decoupled_planar_plant.hpp"
#include "mobman/references/base_trajectory.hpp"
#include "mobman/sim/run.hpp"

namespace mobman {

// [simulation]: the run and the plant's initial state.
struct PlanarRunOptions {
  sim::SimulationOptions simulation;
  Eigen::Vector3d initial_pose = Eigen::Vector3d::Constant(kUnset);      // [X, Y, theta] world
  Eigen::Vector3d initial_velocity = Eigen::Vector3d::Constant(kUnset);  // [X', Y', theta'] world
  static auto fields() {
    using S = PlanarRunOptions;
    using namespace options;
    return std::make_tuple(inline_options("simulation", &S::simulation, "duration, dt, substeps, integrator"),
                           option("initial_pose", &S::initial_pose, finite(), "[X, Y, theta] at t = 0 [m, m, rad]"),
                           option("initial_velocity", &S::initial_velocity, finite(),
                                  "[X', Y', theta'] at t = 0 [m/s, m/s, rad/s]"));
  }
  DecoupledPlanarPlant::State initial_state() const;
};

// The indirect form (4.2)-(4.32) tracking `reference`.
sim::RunResult run_planar_mrac(const PlanarPlantOptions& plant, const PlanarMracOptions& controller,
                               const BaseTrajectory& reference, const PlanarRunOptions& run);
// The direct form.
sim::RunResult run_planar_direct_mrac(const PlanarPlantOptions& plant, const PlanarDirectMracOptions& controller,
                                      const BaseTrajectory& reference, const PlanarRunOptions& run);

// Step of `step.size` [m] in x_d from rest, the estimators frozen at
// (m_hat, I_hat) (the indirect form).
sim::RunResult planar_step_response(const PlanarPlantOptions& plant, const PlanarMracOptions& controller,
                                    double m_hat, double I_hat, const StepOptions& step, double dt);
// The same for the direct form with the x law's parameters frozen at theta_x
// = [theta1, theta2, theta3, c0].
sim::RunResult planar_direct_step_response(const PlanarPlantOptions& plant, const PlanarDirectMracOptions& controller,
                                           const Eigen::Vector4d& theta_x, const StepOptions& step, double dt);

}  // namespace mobman
