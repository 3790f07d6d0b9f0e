#pragma once
// The base's motion controller of seed Fig 3.23: the kinematic tracking law
// (control/base/kinematic_tracking.hpp) gives eta_c from the pose error, and a
// velocity loop turns eta_c into side voltages through the drive stage --
// the PI loop on the reduced model (control/base/velocity_controller.hpp) or
// the adaptive one (control/base/velocity_mrac.hpp). A Controller
// (control/interface.hpp) of the base plants: Measurement = BaseMeasurement,
// Sample = BaseReferenceSample, Input = side voltages [V].
// Channels: velocity_command eta_c [m/s, rad/s], tracking_error [e_x, e_y,
// e_theta] (the guide point's, body frame), and the velocity loop's.
#include "mobman/control/base/kinematic_tracking.hpp"
#include "mobman/control/base/velocity_controller.hpp"
#include "mobman/control/base/velocity_mrac.hpp"
#include "mobman/options.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

// The [controller] table of the base's tracking: both laws' gains in one table.
struct BaseTrackingGains {
  KinematicTrackingGains kinematic;
  VelocityControllerGains velocity;
  static auto fields() {
    using S = BaseTrackingGains;
    using namespace options;
    return std::make_tuple(inline_options("kinematic", &S::kinematic, "Kanayama's law (3.127)"),
                           inline_options("velocity", &S::velocity, "the velocity loop on (3.121)"));
  }
};

template <class VelocityLoop>
class BaseTrackingController {
 public:
  // `loop_options`: VelocityControllerGains or VelocityMracOptions, as the loop takes.
  template <class LoopOptions>
  BaseTrackingController(const BaseParams& model, const KinematicTrackingGains& kinematic,
                         const LoopOptions& loop_options, double dt)
      : kinematic_(kinematic, model.x_icr), velocity_(model, loop_options, dt) {}

  void reset() noexcept { velocity_.reset(); }

  Eigen::Vector2d step(const BaseMeasurement& y, const BaseReferenceSample& r, double /*t*/) noexcept {
    eta_c_ = kinematic_.command(y.pose, r);
    error_ = kinematic_.error(y.pose, r.q);
    return velocity_.step(y, eta_c_, r.eta_dot);
  }

  const Eigen::Vector2d& velocity_command() const noexcept { return eta_c_; }
  const Eigen::Vector3d& tracking_error() const noexcept { return error_; }  // [e_x, e_y, e_th] of the guide point
  const VelocityLoop& velocity() const noexcept { return velocity_; }
  VelocityLoop& velocity() noexcept { return velocity_; }

  void channels(sim::Log& log) const {
    log.add({{"velocity_command", 2}, {"tracking_error", 3}});
    velocity_.channels(log);
  }
  void record(sim::LogRow& row) const noexcept {
    row.put(eta_c_, error_);
    velocity_.record(row);
  }

 private:
  KinematicTracking kinematic_;
  VelocityLoop velocity_;
  Eigen::Vector2d eta_c_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d error_ = Eigen::Vector3d::Zero();
};

// Fig 3.23 with the PI velocity loop, and with the adaptive one.
using PiBaseTracking = BaseTrackingController<VelocityController>;
using MracBaseTracking = BaseTrackingController<VelocityMrac>;

}  // namespace mobman
