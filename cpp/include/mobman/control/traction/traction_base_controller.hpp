#pragma once
// Traction control of the four-wheel base on its track (docs/traction.md,
// "Four wheels"). One outer loop for every kind: the path follower turns the
// track's sample and the pose into a speed and a yaw-rate command,
//   V_c = V_d - k_s e_long,  r_c = r_d + k_psi (psi_d - psi) - k_y e_lat
// (e_long, e_lat: the pose's offset in the track's frame), and the side
// wheel speeds omega_L,R = (V_c -/+ c r_c) / R. Then, per kind:
//   kMrac  the seed's 4WD coordination: while a wheel's measured slip
//          exceeds kappa_lim its road cannot take the torque, and a cut of
//          the speed references grows, cut' = cut_rate (max_i kappa_i -
//          kappa_lim) (cut >= 0, falling back when the slip is below the
//          limit); the cut is taken from all four references, so that the
//          sides' difference (the yaw command) stays and the other side
//          follows; each wheel's speed under its direct MRAC
//          (control/traction/wheel_speed_mrac.hpp). With slip_limit_kind = estimated, each
//          wheel's limit follows the peak of its estimated mu-slip curve
//          (control/traction/mu_slip_estimator.hpp) instead of the fixed
//          slip_limit, and the cut grows with the largest excess
//          max_i (|kappa_i| - kappa_lim,i).
//   kPi    the same references without cap or coordination, a PI per wheel.
//   kNone  no traction control: the body's speed and yaw rate under two PI
//          loops (force, yaw moment), the same torque on both wheels of a
//          side; the wheels' speeds are not looked at.
// Sampled controller of TractionBasePlant along a Track.
// Channels: omega_ref (4), tau_cmd (4), theta_road (4: theta_3 of each
// wheel's MRAC, the friction it uses), speed_cut [rad/s], slip_limit (4:
// kappa_lim,i), peak_mu (4: the estimated mu*, 0 with the fixed limit).
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>

#include "mobman/control/traction/mu_slip_estimator.hpp"
#include "mobman/control/traction/wheel_speed_mrac.hpp"
#include "mobman/model/base_params.hpp"
#include "mobman/options.hpp"
#include "mobman/plants/traction_base_plant.hpp"
#include "mobman/references/track.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

enum class TractionControlKind { kMrac, kPi, kNone };
// kappa_lim of the kMrac cut: the fixed slip_limit, or each wheel's from its estimated peak.
enum class SlipLimitKind { kFixed, kEstimated };

struct TractionBaseControlOptions {
  TractionControlKind kind = TractionControlKind::kMrac;
  double torque_limit = kUnset;   // per wheel [N m]
  double speed_gain = kUnset;     // k_s [1/s]
  double heading_gain = kUnset;   // k_psi [1/s]
  double lateral_gain = kUnset;   // k_y [1/(m s)]
  double slip_limit = kUnset;     // kappa_lim, in (0, 1)
  double cut_rate = kUnset;       // [rad/s^2 per unit slip]
  WheelSpeedMracOptions mrac;     // each wheel's (kMrac)
  WheelPiOptions pi;              // each wheel's (kPi)
  double body_bandwidth = kUnset; // the body loops' double pole (kNone) [rad/s]
  SlipLimitKind slip_limit_kind = SlipLimitKind::kFixed;
  std::optional<MuSlipEstimatorOptions> peak_seeking;  // the estimators (slip_limit_kind = estimated)
  static auto fields() {
    using S = TractionBaseControlOptions;
    using namespace options;
    return std::make_tuple(option("kind", &S::kind, "mrac, pi or none"),
                           option("torque_limit", &S::torque_limit, positive(), "per wheel [N m]"),
                           option("speed_gain", &S::speed_gain, non_negative(), "k_s of the along-track error [1/s]"),
                           option("heading_gain", &S::heading_gain, non_negative(), "k_psi [1/s]"),
                           option("lateral_gain", &S::lateral_gain, non_negative(), "k_y [1/(m s)]"),
                           option("slip_limit", &S::slip_limit, open_between(0.0, 1.0), "kappa_lim of the cap"),
                           option("cut_rate", &S::cut_rate, positive(), "growth of the cut per unit excess slip [rad/s^2]"),
                           option("mrac", &S::mrac, "each wheel's direct MRAC (kind = mrac)"),
                           option("pi", &S::pi, "each wheel's PI (kind = pi)"),
                           option("body_bandwidth", &S::body_bandwidth, positive(),
                                  "double pole of the body's speed and yaw loops (kind = none) [rad/s]"),
                           option("slip_limit_kind", &S::slip_limit_kind,
                                  "kind = mrac: 'fixed' (slip_limit) or 'estimated' (each wheel's from its "
                                  "estimated mu-slip peak, peak_seeking)"),
                           option("peak_seeking", &S::peak_seeking,
                                  "each wheel's mu-slip estimator (slip_limit_kind = estimated)"));
  }
  // slip_limit_kind = estimated needs peak_seeking.
  void check(const std::string& where) const;
};

class TractionBaseController {
 public:
  using Wheels = Eigen::Vector4d;
  // Validates (ModelError naming controller.<key>); `wheel` is the plant's (slip floor, J_w, b).
  TractionBaseController(const BaseParams& vehicle, const TractionBaseControlOptions& options,
                         const WheelOptions& wheel, double dt);
  TractionBasePlant::Input step(const TractionBasePlant::Measurement& x, const TrackSample& r, double t) noexcept;

  void channels(sim::Log& log) const {
    log.add({{"omega_ref", 4}, {"tau_cmd", 4}, {"theta_road", 4}, {"speed_cut", 1}, {"slip_limit", 4}, {"peak_mu", 4}});
  }
  void record(sim::LogRow& row) const noexcept {
    row.put(last_ref_, last_tau_, last_theta_, last_cut_, last_limit_, last_peak_);
  }

 private:
  // (V_c, r_c) of the path follower.
  Eigen::Vector2d command(const TractionBasePlant::Measurement& x, const TrackSample& r) const noexcept;
  // The wheel speeds of (V_c, r_c), capped and coordinated for kMrac.
  Wheels references(const TractionBasePlant::Measurement& x, const Eigen::Vector2d& cmd) noexcept;
  // kappa_lim,i: fixed, or from each wheel's estimator fed with the torque of the last period.
  void update_limits(const TractionBasePlant::Measurement& x, const Wheels& slip) noexcept;
  Wheels body_torques(const TractionBasePlant::Measurement& x, const Eigen::Vector2d& cmd) noexcept;

  BaseParams vehicle_;
  TractionBaseControlOptions opt_;
  double floor_, dt_;
  std::array<WheelSpeedMrac, 4> mrac_;
  std::array<WheelPi, 4> pi_;
  std::array<std::optional<MuSlipEstimator>, 4> peak_;
  WheelPi speed_loop_, yaw_loop_;
  Wheels fz0_;  // the static loads the estimators divide by [N]
  Wheels last_ref_ = Wheels::Zero(), last_tau_ = Wheels::Zero(), last_theta_ = Wheels::Zero();
  Wheels last_limit_ = Wheels::Zero(), last_peak_ = Wheels::Zero();
  double last_cut_ = 0.0;
  bool started_ = false;  // the MRACs start at rest at the first measured wheel speeds
};

}  // namespace mobman

namespace mobman::options {
template <>
struct EnumNames<TractionControlKind> {
  static constexpr std::pair<TractionControlKind, const char*> values[] = {
      {TractionControlKind::kMrac, "mrac"}, {TractionControlKind::kPi, "pi"}, {TractionControlKind::kNone, "none"}};
};
template <>
struct EnumNames<SlipLimitKind> {
  static constexpr std::pair<SlipLimitKind, const char*> values[] = {{SlipLimitKind::kFixed, "fixed"},
                                                                     {SlipLimitKind::kEstimated, "estimated"}};
};
}  // namespace mobman::options
