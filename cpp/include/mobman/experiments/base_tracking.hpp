#pragma once
// The base's trajectory-tracking experiment as a configuration of the loop
// (sim/loop.hpp): a base plant (free body with friction, or the constrained
// model), the motion controller of Fig 3.23 and a BaseTrajectory, recorded
// into a Log with the channels listed in BaseRecorder.
#include <string>

#include "mobman/references/base_trajectory.hpp"
#include "mobman/plants/constrained_plant.hpp"
#include "mobman/plants/free_body_plant.hpp"
#include "mobman/control/base/base_tracking_controller.hpp"
#include "mobman/sim/log.hpp"
#include "mobman/sim/loop.hpp"

namespace mobman::sim {

enum class BasePlantKind { kFreeBody, kConstrained };

// Records, per sample [units, frame]:
//   t [s]; pose [X, Y, theta] (world); body_velocity [v_x, v_y, omega] (body);
//   current [i_L, i_R] [A]; wheel_speed [w_L, w_R] [rad/s];
//   reference_pose [X_d, Y_d, theta_d]; reference_eta [v_d, omega_d];
//   velocity_command eta_c [v_c, omega_c]; tracking_error [e_x, e_y, e_theta] (body, guide point);
//   voltage [u_L, u_R] [V]; side_torque [tau_L, tau_R] = (3.70) of the current [N m];
//   torque_demand [N m] (velocity controller, before limits); current_limit [A].
class BaseRecorder {
 public:
  BaseRecorder(Log& log, const BaseTrackingController& controller, const BaseParams& plant_params);
  template <class State>
  void operator()(int k, double t, const State& /*x*/, const BaseMeasurement& y, const BaseReferenceSample& r,
                  const Eigen::Vector2d& u) noexcept {
    record(k, t, y, r, u);
  }

 private:
  void record(int k, double t, const BaseMeasurement& y, const BaseReferenceSample& r, const Eigen::Vector2d& u) noexcept;
  Log& log_;
  const BaseTrackingController& ctl_;
  BaseParams p_;
  int t_, pose_, vel_, cur_, wheel_, rpose_, reta_, etac_, err_, volt_, tau_, demand_, limit_;
};

struct BaseTrackingSettings {
  LoopSettings loop;
  BasePlantKind plant = BasePlantKind::kFreeBody;
  Eigen::Vector3d initial_pose = Eigen::Vector3d::Zero();           // world [X, Y, theta]
  Eigen::Vector3d initial_body_velocity = Eigen::Vector3d::Zero();  // body [v_x, v_y, omega]
};

struct BaseTrackingResult {
  Log log;
  LoopResult loop;
};

// Runs the experiment: `plant` is the true vehicle, `model` the controller's
// model of it (equal for an exact model). Throws ModelError on bad settings.
BaseTrackingResult run_base_tracking(const BaseParams& plant, const BaseParams& model,
                                     const KinematicTrackingGains& kinematic, const VelocityControllerGains& velocity,
                                     const BaseTrajectory& reference, const BaseTrackingSettings& settings);

}  // namespace mobman::sim
