#pragma once
// The seed's MRAC experiment (chapter 5, Figs 5.1-5.5) as a configuration of
// the loop: DecoupledPlanarPlant (the model the seed assumes) with the
// continuous-time PlanarMrac integrated alongside (sim/closed_loop.hpp),
// tracking a BaseTrajectory; and the step response of x with the estimates
// frozen (Fig 5.5).
#include "mobman/references/base_trajectory.hpp"
#include "mobman/plants/decoupled_planar_plant.hpp"
#include "mobman/control/adaptive/planar_mrac.hpp"
#include "mobman/sim/log.hpp"
#include "mobman/sim/loop.hpp"

namespace mobman::sim {

struct PlanarMracSettings {
  LoopSettings loop;
  Eigen::Vector3d initial_pose = Eigen::Vector3d::Zero();      // [X, Y, theta] world
  Eigen::Vector3d initial_velocity = Eigen::Vector3d::Zero();  // [X', Y', theta'] world
};

// Channels, per sample: t [s]; pose, velocity (world); reference_pose (q_d);
// reference_input (r of each axis); input u [N, N, N m]; estimates (the m_hat
// of the x law, of the y law, I_hat); mass_estimates [m1_hat, m2_hat];
// truth [m, I] of the plant at t. Throws ModelError on bad settings.
Log run_planar_mrac(const DecoupledPlanarPlant& plant, const PlanarMracOptions& options,
                    const BaseTrajectory& reference, const PlanarMracSettings& settings);

// Response of the closed loop to a step of `step` [m] in x_d (y_d = theta_d = 0)
// with the estimators frozen at options' initial values: channels t, pose, input.
Log planar_step_response(const DecoupledPlanarPlant& plant, const PlanarMracOptions& options, double step,
                         const LoopSettings& loop);

}  // namespace mobman::sim
