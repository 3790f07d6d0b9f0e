#include "mobman/control/traction/wheel_control.hpp"

#include <algorithm>
#include <cmath>

namespace mobman {

WheelReference::WheelReference(const WheelReferenceOptions& options, const std::string& where) : opt_(options) {
  validate(opt_, where);
}

WheelReferenceSample WheelReference::sample(double t) const noexcept {
  WheelReferenceSample s;
  s.by_slip = opt_.kind == WheelReferenceKind::kSlip;
  s.slip = opt_.slip;
  const double ramp = std::min(t / opt_.ramp_time, 1.0);
  constexpr double kTwoPi = 6.283185307179586;
  s.omega = ramp * (opt_.cruise + opt_.swing * std::sin(kTwoPi * t / opt_.period));
  return s;
}

WheelController::WheelController(const WheelControlOptions& options, double wheel_radius, double slip_floor, double dt)
    : opt_((validate(options, "controller"), options)),
      radius_(wheel_radius),
      floor_(slip_floor),
      mrac_(opt_.mrac, dt, "controller.mrac"),
      pi_(opt_.pi, dt, "controller.pi") {
  mrac_.reset(0.0);
  mrac_.set_frozen(opt_.kind == WheelControlKind::kFrozen);
}

Eigen::Vector2d WheelController::step(const QuarterVehiclePlant::Measurement& x, const WheelReferenceSample& r,
                                      double) noexcept {
  const double v = x(1), omega = x(2);
  // Slip control: the wheel speed of kappa_ref at the ground speed (floored, so that it starts from rest).
  const double ref = r.by_slip ? std::max(v, floor_) / (radius_ * (1.0 - r.slip)) : r.omega;
  const double adaptive = mrac_.command(omega, ref);
  const double raw = opt_.kind == WheelControlKind::kPi ? pi_.command(mrac_.model_speed() - omega, opt_.torque_limit)
                                                        : adaptive;
  const double tau = std::clamp(raw, -opt_.torque_limit, opt_.torque_limit);
  last_ref_ = ref;
  last_model_ = mrac_.model_speed();
  last_tau_ = tau;
  mrac_.advance(tau, omega, ref);
  return Eigen::Vector2d(tau, 0.0);
}

}  // namespace mobman
