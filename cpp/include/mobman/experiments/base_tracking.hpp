#pragma once
// The base's trajectory tracking (seed §3.3.4-3.3.5, Figs 3.23-3.25): a base
// plant (free body with friction, or the constrained model), the motion
// controller of Fig 3.23 with the PI velocity loop (PiBaseTracking) and a
// base trajectory, run and recorded by sim::run. BaseTrackingOptions is the
// experiment's configuration (python/mobman/data/base_tracking.toml).
#include "mobman/control/base/base_tracking_controller.hpp"
#include "mobman/options.hpp"
#include "mobman/plants/constrained_plant.hpp"
#include "mobman/plants/free_body_plant.hpp"
#include "mobman/references/base_trajectory.hpp"
#include "mobman/sim/run.hpp"

namespace mobman {

enum class BasePlantKind { kFreeBody, kConstrained };

struct BaseTrackingOptions {
  sim::SimulationOptions simulation;
  BasePlantKind plant = BasePlantKind::kFreeBody;
  Eigen::Vector3d initial_pose = Eigen::Vector3d::Constant(kUnset);      // world [X, Y, theta]
  Eigen::Vector3d initial_velocity = Eigen::Vector3d::Constant(kUnset);  // body [v_x, v_y, omega]
  BaseTrackingGains controller;
  static auto fields() {
    using S = BaseTrackingOptions;
    using namespace options;
    return std::make_tuple(inline_options("simulation", &S::simulation, "duration, dt, substeps, integrator"),
                           option("plant", &S::plant, "the simulated base"),
                           option("initial_pose", &S::initial_pose, finite(), "world [X, Y, theta] at t = 0 [m, m, rad]"),
                           option("initial_velocity", &S::initial_velocity, finite(),
                                  "body [v_x, v_y, omega] at t = 0 [m/s, m/s, rad/s]"),
                           option("controller", &S::controller, "the motion controller's gains"));
  }
  // The velocity loop's bandwidths below the sampling rate of dt.
  void check(const std::string& where) const {
    controller.velocity.check_rate(simulation.dt, options::join(where, "controller"), options::join(where, "dt"));
  }
};

// The constrained plant's state at a pose and a body velocity (it keeps v_x and omega).
ConstrainedPlant::State constrained_state(const Eigen::Vector3d& pose, const Eigen::Vector3d& body_velocity);

// Throws ModelError naming `duration` when the reference ends before the run.
void require_reference_covers(const BaseTrajectory& reference, const sim::LoopSettings& loop);

// `plant` is the true vehicle, `model` the controller's model of it. Throws
// ModelError on bad options.
sim::RunResult run_base_tracking(const BaseParams& plant, const BaseParams& model, const BaseTrajectory& reference,
                                 const BaseTrackingOptions& options);

}  // namespace mobman

namespace mobman::options {
template <>
struct EnumNames<BasePlantKind> {
  static constexpr std::pair<BasePlantKind, const char*> values[] = {{BasePlantKind::kFreeBody, "free_body"},
                                                                     {BasePlantKind::kConstrained, "constrained"}};
};
}  // namespace mobman::options
