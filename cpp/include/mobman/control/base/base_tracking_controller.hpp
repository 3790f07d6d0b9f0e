#pragma once
// The base's motion controller of seed Fig 3.23: the kinematic tracking law
// (control/base/kinematic_tracking.hpp) gives eta_c from the pose error, the
// dynamic velocity controller (control/base/velocity_controller.hpp) turns eta_c
// into side voltages through the drive model. Satisfies the Controller
// concept of sim/loop.hpp for the base plants (Measurement = BaseMeasurement,
// Reference sample = BaseReferenceSample, Input = side voltages).
#include "mobman/control/base/kinematic_tracking.hpp"
#include "mobman/control/base/velocity_controller.hpp"

namespace mobman {

class BaseTrackingController {
 public:
  BaseTrackingController(const BaseParams& model, const KinematicTrackingGains& kin, const VelocityControllerGains& vel,
                         double dt)
      : kinematic_(kin, model.x_icr), velocity_(model, vel, dt) {}

  void reset() noexcept { velocity_.reset(); }

  Eigen::Vector2d step(const BaseMeasurement& m, const BaseReferenceSample& r, double /*t*/) noexcept {
    eta_c_ = kinematic_.command(m.pose, r);
    error_ = kinematic_.error(m.pose, r.q);
    return velocity_.step(m, eta_c_, r.eta_dot);
  }

  const Eigen::Vector2d& velocity_command() const noexcept { return eta_c_; }
  const Eigen::Vector3d& tracking_error() const noexcept { return error_; }  // [e_x, e_y, e_th] of the guide point
  const VelocityController& velocity() const noexcept { return velocity_; }

 private:
  KinematicTracking kinematic_;
  VelocityController velocity_;
  Eigen::Vector2d eta_c_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d error_ = Eigen::Vector3d::Zero();
};

}  // namespace mobman
