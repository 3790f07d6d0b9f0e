#pragma once
// Issue 7's "consistent" MRAC experiment as a configuration of the loop
// (sim/loop.hpp): the free-body friction plant of the skid-steer base (with
// an optional payload), driven through the electrical drive by the kinematic
// tracking law (control/base/kinematic_tracking.hpp), whose velocity command
// eta_c is the reference of the adaptive velocity controller
// (control/base/velocity_mrac.hpp); and the step response of v with the
// estimates frozen. docs/mrac.md.
#include "mobman/references/base_trajectory.hpp"
#include "mobman/plants/free_body_plant.hpp"
#include "mobman/control/base/kinematic_tracking.hpp"
#include "mobman/control/base/velocity_mrac.hpp"
#include "mobman/experiments/base_tracking.hpp"  // BasePlantKind
#include "mobman/sim/log.hpp"
#include "mobman/sim/loop.hpp"

namespace mobman::sim {

// Kinematic tracking law + adaptive velocity controller: a Controller of the loop.
class BaseMracController {
 public:
  BaseMracController(const BaseParams& model, const KinematicTrackingGains& kin, const VelocityMracOptions& mrac,
                     double dt)
      : kinematic_(kin, model.x_icr), mrac_(model, mrac, dt) {}

  Eigen::Vector2d step(const BaseMeasurement& y, const BaseReferenceSample& r, double /*t*/) noexcept {
    eta_c_ = kinematic_.command(y.pose, r);
    error_ = kinematic_.error(y.pose, r.q);
    return mrac_.step(y, eta_c_, r.eta_dot);
  }

  VelocityMrac& mrac() noexcept { return mrac_; }
  const VelocityMrac& mrac() const noexcept { return mrac_; }
  const Eigen::Vector2d& velocity_command() const noexcept { return eta_c_; }
  const Eigen::Vector3d& guide_error() const noexcept { return error_; }  // [e_x, e_y, e_th], body frame

 private:
  KinematicTracking kinematic_;
  VelocityMrac mrac_;
  Eigen::Vector2d eta_c_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d error_ = Eigen::Vector3d::Zero();
};

struct Payload {
  double time = 0;         // [s]
  double mass = 0;         // m after [kg]
  double yaw_inertia = 0;  // I after [kg m^2]
};

struct BaseMracSettings {
  LoopSettings loop;
  Eigen::Vector3d initial_pose = Eigen::Vector3d::Zero();           // world [X, Y, theta]
  Eigen::Vector3d initial_body_velocity = Eigen::Vector3d::Zero();  // body [v_x, v_y, omega]
  BasePlantKind plant = BasePlantKind::kFreeBody;  // or the constrained model (3.121) (no payload)
  bool payload = false;
  Payload load;
};

// Channels, per sample [units, frame]: t; pose [X, Y, theta] (world);
// body_velocity [v_x, v_y, omega] (body); reference_pose, reference_eta
// [v_d, omega_d]; velocity_command eta_c; reference_input r; model_velocity
// eta_m; estimates [m_hat, J_hat]; truth [m, I, J = I + m x_ICR^2] of the plant
// at t (x_ICR of the model); guide_error [e_x, e_y, e_th]; current [A];
// current_reference [A]; current_limit [A]; side_torque [N m]; voltage [V];
// saturated (1 while a current reference is clamped); adapting (1 while the
// estimator runs); regressor [Phi_m,v, Phi_J,v, Phi_m,w, Phi_J,w] (the
// parametric model's columns, VelocityMrac::regressor). Throws ModelError on bad settings or a diverged run.
Log run_base_mrac(const BaseParams& plant, const BaseParams& model, const KinematicTrackingGains& kinematic,
                  const VelocityMracOptions& options, const BaseTrajectory& reference, const BaseMracSettings& settings);

// Step of `step` [m/s] in the v command (omega_c = 0) from rest, the
// estimates frozen at `theta` = [m_hat, J_hat], on the free-body plant:
// channels t, body_velocity, model_velocity, current_reference, saturated.
Log base_mrac_step_response(const BaseParams& plant, const BaseParams& model, const VelocityMracOptions& options,
                            const Eigen::Vector2d& theta, double step, const LoopSettings& loop);

}  // namespace mobman::sim
