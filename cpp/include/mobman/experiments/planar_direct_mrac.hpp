#pragma once
// The seed's MRAC experiment (chapter 5) with the direct form of the adaptive
// controller (PlanarDirectMrac): the same plant, trajectory and step response
// as experiments/planar_mrac.hpp (the indirect form), for the comparison of
// docs/mrac.md, "Direct form".
#include "mobman/references/base_trajectory.hpp"
#include "mobman/plants/decoupled_planar_plant.hpp"
#include "mobman/control/adaptive/planar_direct_mrac.hpp"
#include "mobman/sim/log.hpp"
#include "mobman/sim/loop.hpp"
#include "mobman/experiments/planar_mrac.hpp"

namespace mobman::sim {

// Channels as run_planar_mrac (estimates: the masses and inertia the axes'
// parameters imply; mass_estimates: those of x and y), plus parameters (12:
// theta1, theta2, theta3, c0 of x, y, theta) and model_output (y_m of x, y,
// theta). Throws ModelError on bad settings or if the state becomes non-finite.
Log run_planar_direct_mrac(const DecoupledPlanarPlant& plant, const PlanarDirectMracOptions& options,
                           const BaseTrajectory& reference, const PlanarMracSettings& settings);

// Step of `step` [m] in x_d with the parameters frozen at theta_x (the x
// law's [theta1, theta2, theta3, c0]); channels t, pose, input.
Log planar_direct_step_response(const DecoupledPlanarPlant& plant, const PlanarDirectMracOptions& options,
                                const Eigen::Vector4d& theta_x, double step, const LoopSettings& loop);

}  // namespace mobman::sim
