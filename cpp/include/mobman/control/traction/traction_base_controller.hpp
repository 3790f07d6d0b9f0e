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
//          (control/traction/wheel_speed_mrac.hpp).
//   kPi    the same references without cap or coordination, a PI per wheel.
//   kNone  no traction control: the body's speed and yaw rate under two PI
//          loops (force, yaw moment), the same torque on both wheels of a
//          side; the wheels' speeds are not looked at.
// Sampled controller of TractionBasePlant along a Track.
// Channels: omega_ref (4), tau_cmd (4), theta_road (4: theta_3 of each
// wheel's MRAC, the friction it uses), speed_cut [rad/s].
#include <Eigen/Core>
#include <array>
#include <string>

#include "mobman/control/traction/wheel_speed_mrac.hpp"
#include "mobman/model/base_params.hpp"
#include "mobman/options.hpp"
#include "mobman/plants/traction_base_plant.hpp"
#include "mobman/references/track.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

enum class TractionControlKind { kMrac, kPi, kNone };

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
                                  "double pole of the body's speed and yaw loops (kind = none) [rad/s]"));
  }
};

class TractionBaseController {
 public:
  using Wheels = Eigen::Vector4d;
  // Validates (ModelError naming controller.<key>); slip_floor is the plant's.
  TractionBaseController(const BaseParams& vehicle, const TractionBaseControlOptions& options, double slip_floor,
                         double dt);
  TractionBasePlant::Input step(const TractionBasePlant::Measurement& x, const TrackSample& r, double t) noexcept;

  void channels(sim::Log& log) const {
    log.add({{"omega_ref", 4}, {"tau_cmd", 4}, {"theta_road", 4}, {"speed_cut", 1}});
  }
  void record(sim::LogRow& row) const noexcept { row.put(last_ref_, last_tau_, last_theta_, last_cut_); }

 private:
  // (V_c, r_c) of the path follower.
  Eigen::Vector2d command(const TractionBasePlant::Measurement& x, const TrackSample& r) const noexcept;
  // The wheel speeds of (V_c, r_c), capped and coordinated for kMrac.
  Wheels references(const TractionBasePlant::Measurement& x, const Eigen::Vector2d& cmd) noexcept;
  Wheels body_torques(const TractionBasePlant::Measurement& x, const Eigen::Vector2d& cmd) noexcept;

  BaseParams vehicle_;
  TractionBaseControlOptions opt_;
  double floor_, dt_;
  std::array<WheelSpeedMrac, 4> mrac_;
  std::array<WheelPi, 4> pi_;
  WheelPi speed_loop_, yaw_loop_;
  Wheels last_ref_ = Wheels::Zero(), last_tau_ = Wheels::Zero(), last_theta_ = Wheels::Zero();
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
}  // namespace mobman::options
