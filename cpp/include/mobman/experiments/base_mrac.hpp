#pragma once
// The physically consistent form of the seed's MRAC (docs/mrac.md): the
// free-body friction plant of the skid-steer base (or the constrained
// model), driven through the drive stage by the kinematic tracking law whose
// velocity command is the reference of the adaptive velocity loop
// (MracBaseTracking, control/base/velocity_mrac.hpp); and the step response
// of v with the estimates frozen. BaseMracOptions is the configuration
// (the [consistent] tables of python/mobman/data/mrac.toml).
#include <optional>

#include "mobman/control/base/base_tracking_controller.hpp"
#include "mobman/control/base/velocity_command.hpp"
#include "mobman/references/base_steps.hpp"
#include "mobman/experiments/base_tracking.hpp"
#include "mobman/options.hpp"
#include "mobman/plants/payload.hpp"
#include "mobman/sim/run.hpp"

namespace mobman {

struct BaseMracOptions {
  double duration = kUnset;  // [s]
  double dt = kUnset;        // control period [s]
  BasePlantKind plant = BasePlantKind::kFreeBody;
  Eigen::Vector3d initial_pose = Eigen::Vector3d::Constant(kUnset);      // world [X, Y, theta]
  Eigen::Vector3d initial_velocity = Eigen::Vector3d::Constant(kUnset);  // body [v_x, v_y, omega]
  KinematicTrackingGains kinematic;
  VelocityMracOptions controller;
  std::optional<Payload> payload;  // free-body plant only
  static auto fields() {
    using S = BaseMracOptions;
    using namespace options;
    return std::make_tuple(option("duration", &S::duration, positive(), "simulated time [s]"),
                           option("dt", &S::dt, positive(), "control period [s]"),
                           with_default(option("plant", &S::plant, "the simulated base"), BasePlantKind::kFreeBody),
                           option("initial_pose", &S::initial_pose, finite(), "world [X, Y, theta] at t = 0 [m, m, rad]"),
                           option("initial_velocity", &S::initial_velocity, finite(),
                                  "body [v_x, v_y, omega] at t = 0 [m/s, m/s, rad/s]"),
                           option("kinematic", &S::kinematic, "Kanayama's law (3.127)"),
                           option("controller", &S::controller, "the adaptive velocity loop"),
                           option("payload", &S::payload, "a payload put on board (absent: none)"));
  }
  void check(const std::string& where) const;
};

// The step of a frozen velocity loop: `size` [m/s] in the v command from rest, for `duration` [s].
struct StepOptions {
  double size = kUnset;
  double duration = kUnset;
  static auto fields() {
    using S = StepOptions;
    using namespace options;
    return std::make_tuple(option("size", &S::size, finite(), "the step"),
                           option("duration", &S::duration, positive(), "how long the response is simulated [s]"));
  }
  void check(const std::string& where) const;
};

// `plant` is the true vehicle (its payload from options), `model` the
// controller's model (geometry, friction, drive; its mass and inertia are
// what the loop estimates).
sim::RunResult run_base_mrac(const BaseParams& plant, const BaseParams& model, const BaseTrajectory& reference,
                             const BaseMracOptions& options);

// Step of `step.size` [m/s] in the v command (omega_c = 0) from rest on the
// free-body plant, the estimates frozen at theta = [m_hat, J_hat] (projected
// onto the estimator's set).
sim::RunResult base_mrac_step_response(const BaseParams& plant, const BaseParams& model,
                                       const VelocityMracOptions& controller, const Eigen::Vector2d& theta,
                                       const StepOptions& step, double dt);

}  // namespace mobman
