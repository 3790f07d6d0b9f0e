#pragma once
// A velocity loop of the base commanded with a constant eta_c = [v_c, omega_c]
// and no feed-forward, the kinematic loop open: the step responses of the
// velocity loops. A Controller (control/interface.hpp) of the base plants
// (it ignores the reference's pose). Channels: velocity_command and the loop's.
#include "mobman/control/base/velocity_controller.hpp"
#include "mobman/control/base/velocity_mrac.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

template <class VelocityLoop>
class VelocityCommand {
 public:
  template <class LoopOptions>
  VelocityCommand(const BaseParams& model, const LoopOptions& loop_options, double dt, const Eigen::Vector2d& eta_c)
      : velocity_(model, loop_options, dt), eta_c_(eta_c) {
    if (!eta_c.allFinite()) throw ModelError("velocity_command: must be finite");
  }

  Eigen::Vector2d step(const BaseMeasurement& y, const BaseReferenceSample& /*r*/, double /*t*/) noexcept {
    return velocity_.step(y, eta_c_, Eigen::Vector2d::Zero());
  }

  const VelocityLoop& velocity() const noexcept { return velocity_; }
  VelocityLoop& velocity() noexcept { return velocity_; }

  void channels(sim::Log& log) const {
    log.add("velocity_command", 2);
    velocity_.channels(log);
  }
  void record(sim::LogRow& row) const noexcept {
    row.put(eta_c_);
    velocity_.record(row);
  }

 private:
  VelocityLoop velocity_;
  Eigen::Vector2d eta_c_;
};

using MracVelocityStep = VelocityCommand<VelocityMrac>;

}  // namespace mobman
