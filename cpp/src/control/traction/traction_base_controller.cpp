#include "mobman/control/traction/traction_base_controller.hpp"

#include <algorithm>
#include <cmath>

#include "mobman/base/slip.hpp"
#include "mobman/base/wheel_friction.hpp"
#include "mobman/math/angles.hpp"
#include "mobman/model/model_error.hpp"

namespace mobman {
namespace {

const TractionBaseControlOptions& validated(const TractionBaseControlOptions& o) {
  validate(o, "controller");
  return o;
}

// Speed PI with the vehicle's mass (force out) and yaw PI with its inertia (moment out).
WheelPiOptions body_loop(double inertia, double bandwidth) { return WheelPiOptions{inertia, bandwidth}; }

}  // namespace

void TractionBaseControlOptions::check(const std::string& where) const {
  if (slip_limit_kind == SlipLimitKind::kEstimated && !peak_seeking)
    throw ModelError(options::join(where, "peak_seeking") + ": needed by slip_limit_kind = 'estimated'");
}

TractionBaseController::TractionBaseController(const BaseParams& vehicle, const TractionBaseControlOptions& options,
                                               const WheelOptions& wheel, double dt)
    : vehicle_(vehicle),
      opt_(validated(options)),
      floor_(wheel.slip_floor),
      dt_(dt),
      mrac_{WheelSpeedMrac(opt_.mrac, dt, "controller.mrac"), WheelSpeedMrac(opt_.mrac, dt, "controller.mrac"),
            WheelSpeedMrac(opt_.mrac, dt, "controller.mrac"), WheelSpeedMrac(opt_.mrac, dt, "controller.mrac")},
      pi_{WheelPi(opt_.pi, dt, "controller.pi"), WheelPi(opt_.pi, dt, "controller.pi"),
          WheelPi(opt_.pi, dt, "controller.pi"), WheelPi(opt_.pi, dt, "controller.pi")},
      speed_loop_(body_loop(vehicle.mass, opt_.body_bandwidth), dt, "controller"),
      yaw_loop_(body_loop(vehicle.yaw_inertia, opt_.body_bandwidth), dt, "controller"),
      fz0_(wheel_normal_loads(vehicle)) {
  last_limit_.setConstant(opt_.slip_limit);
  if (opt_.slip_limit_kind != SlipLimitKind::kEstimated) return;
  const WheelDynamics dynamics{wheel.wheel_inertia, wheel.wheel_damping, vehicle.wheel_radius};
  for (auto& p : peak_) p.emplace(*opt_.peak_seeking, dynamics, dt, "controller.peak_seeking");
}

Eigen::Vector2d TractionBaseController::command(const TractionBasePlant::Measurement& x,
                                                const TrackSample& r) const noexcept {
  const double cd = std::cos(r.pose(2)), sd = std::sin(r.pose(2));
  const double dx = x(0) - r.pose(0), dy = x(1) - r.pose(1);
  const double e_long = cd * dx + sd * dy, e_lat = -sd * dx + cd * dy;
  const double v_c = std::clamp(r.speed - opt_.speed_gain * e_long, 0.0, 2.0 * r.speed);
  const double r_c = r.yaw_rate + opt_.heading_gain * wrap_angle(r.pose(2) - x(2)) - opt_.lateral_gain * e_lat;
  return Eigen::Vector2d(v_c, r_c);
}

TractionBaseController::Wheels TractionBaseController::references(const TractionBasePlant::Measurement& x,
                                                                  const Eigen::Vector2d& cmd) noexcept {
  const double R = vehicle_.wheel_radius, c = vehicle_.half_track;
  const double left = (cmd(0) - c * cmd(1)) / R, right = (cmd(0) + c * cmd(1)) / R;
  Wheels ref(left, left, right, right);
  if (opt_.kind != TractionControlKind::kMrac) return ref;
  const double u = x(3), r = x(5);
  const double side_y[4] = {c, c, -c, -c};
  Wheels slip;
  for (int i = 0; i < 4; ++i) slip(i) = longitudinal_slip(R * x(6 + i), u - r * side_y[i], floor_);
  update_limits(x, slip);
  const double excess = (slip.cwiseAbs() - last_limit_).maxCoeff();
  last_cut_ = std::clamp(last_cut_ + dt_ * opt_.cut_rate * excess, 0.0, std::max(cmd(0), 0.0) / R);
  // The other side follows: the same cut on all four keeps omega_R - omega_L (at most the
  // common speed: the cut never reverses the vehicle).
  return ref.array() - last_cut_;
}

void TractionBaseController::update_limits(const TractionBasePlant::Measurement& x, const Wheels& slip) noexcept {
  if (!peak_[0]) return;
  for (int i = 0; i < 4; ++i) {
    const MuSlipEstimate& e = peak_[i]->update(x(6 + i), last_tau_(i), fz0_(i), slip(i));
    last_limit_(i) = e.slip_limit;
    last_peak_(i) = e.peak_mu;
  }
}

TractionBaseController::Wheels TractionBaseController::body_torques(const TractionBasePlant::Measurement& x,
                                                                    const Eigen::Vector2d& cmd) noexcept {
  const double R = vehicle_.wheel_radius, c = vehicle_.half_track, limit = 4.0 * opt_.torque_limit / R;
  const double force = speed_loop_.command(cmd(0) - x(3), limit);
  const double moment = yaw_loop_.command(cmd(1) - x(5), limit * c);
  // Per wheel: a quarter of the force, and the moment from the sides' difference 4 c F_side... / 2 wheels.
  const double left = R * (force / 4.0 - moment / (4.0 * c)), right = R * (force / 4.0 + moment / (4.0 * c));
  return Wheels(left, left, right, right);
}

TractionBasePlant::Input TractionBaseController::step(const TractionBasePlant::Measurement& x, const TrackSample& r,
                                                      double) noexcept {
  if (!started_)
    for (int i = 0; i < 4; ++i) {
      mrac_[i].reset(x(6 + i));
      if (peak_[i]) peak_[i]->reset(x(6 + i));
    }
  started_ = true;
  const Eigen::Vector2d cmd = command(x, r);
  const Wheels ref = references(x, cmd);
  Wheels tau;
  for (int i = 0; i < 4; ++i) {
    const double omega = x(6 + i);
    double raw = 0.0;
    if (opt_.kind == TractionControlKind::kMrac) raw = mrac_[i].command(omega, ref(i));
    if (opt_.kind == TractionControlKind::kPi) raw = pi_[i].command(ref(i) - omega, opt_.torque_limit);
    tau(i) = raw;
  }
  if (opt_.kind == TractionControlKind::kNone) tau = body_torques(x, cmd);
  tau = tau.cwiseMax(-opt_.torque_limit).cwiseMin(opt_.torque_limit);
  for (int i = 0; i < 4; ++i) {
    mrac_[i].advance(tau(i), x(6 + i), ref(i));
    last_theta_(i) = mrac_[i].parameters()(2);
  }
  last_ref_ = ref;
  last_tau_ = tau;
  TractionBasePlant::Input in = TractionBasePlant::Input::Zero();
  in.head<4>() = tau;
  return in;
}

}  // namespace mobman
