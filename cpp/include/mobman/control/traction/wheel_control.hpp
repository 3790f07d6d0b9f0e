#pragma once
// One wheel's traction control (docs/traction.md): the direct MRAC of its
// speed (control/traction/wheel_speed_mrac.hpp), the same law with its
// parameters frozen at theta(0) (the non-adaptive baseline), or a fixed-gain
// PI; all track the same reference-model speed omega_m and share the torque
// limit. The reference is a wheel speed, or a slip ratio kappa_ref turned
// into the wheel speed v / (R (1 - kappa_ref)) of the measured ground speed
// (slip control, the mu-step case). Sampled controller of QuarterVehiclePlant.
// Channels: omega_ref, omega_m, tau_cmd, theta (4).
#include <Eigen/Core>
#include <string>

#include "mobman/control/traction/wheel_speed_mrac.hpp"
#include "mobman/options.hpp"
#include "mobman/plants/wheel_plant.hpp"
#include "mobman/sim/log.hpp"

namespace mobman {

enum class WheelControlKind { kMrac, kFrozen, kPi };

// omega_r(t) = ramp(t) (cruise + swing sin(2 pi t / period)), ramp(t) = min(t / ramp_time, 1);
// or the slip ratio `slip` (kind = slip).
enum class WheelReferenceKind { kSpeed, kSlip };
struct WheelReferenceOptions {
  WheelReferenceKind kind = WheelReferenceKind::kSpeed;
  double cruise = kUnset;     // [rad/s]
  double swing = kUnset;      // [rad/s]
  double period = kUnset;     // [s]
  double ramp_time = kUnset;  // [s]
  double slip = kUnset;       // kappa_ref (kind = slip), in [0, 0.9]
  static auto fields() {
    using S = WheelReferenceOptions;
    using namespace options;
    return std::make_tuple(option("kind", &S::kind, "speed or slip"),
                           option("cruise", &S::cruise, non_negative(), "cruise wheel speed [rad/s]"),
                           option("swing", &S::swing, non_negative(), "amplitude of the speed's swing [rad/s]"),
                           option("period", &S::period, positive(), "period of the swing [s]"),
                           option("ramp_time", &S::ramp_time, positive(), "time to reach the cruise [s]"),
                           option("slip", &S::slip, between(0.0, 0.9), "kappa_ref (kind = slip) [-]"));
  }
};

struct WheelReferenceSample {
  double omega = 0.0;  // [rad/s] (kind = speed)
  double slip = 0.0;   // kappa_ref (kind = slip)
  bool by_slip = false;
};

class WheelReference {
 public:
  using Sample = WheelReferenceSample;
  explicit WheelReference(const WheelReferenceOptions& options, const std::string& where = "reference");
  Sample sample(double t) const noexcept;

 private:
  WheelReferenceOptions opt_;
};

struct WheelControlOptions {
  WheelControlKind kind = WheelControlKind::kMrac;
  double torque_limit = kUnset;  // |tau| <= T_max [N m]
  WheelSpeedMracOptions mrac;
  WheelPiOptions pi;
  static auto fields() {
    using S = WheelControlOptions;
    using namespace options;
    return std::make_tuple(option("kind", &S::kind, "mrac, frozen (the MRAC without adaptation) or pi"),
                           option("torque_limit", &S::torque_limit, positive(), "T_max [N m]"),
                           option("mrac", &S::mrac, "the direct MRAC (also the reference model of all kinds)"),
                           option("pi", &S::pi, "the PI baseline"));
  }
};

class WheelController {
 public:
  // Validates (ModelError naming controller.<key>); wheel_radius and slip_floor are the plant's.
  WheelController(const WheelControlOptions& options, double wheel_radius, double slip_floor, double dt);
  Eigen::Vector2d step(const QuarterVehiclePlant::Measurement& x, const WheelReferenceSample& r, double t) noexcept;

  void channels(sim::Log& log) const { log.add({{"omega_ref", 1}, {"omega_m", 1}, {"tau_cmd", 1}, {"theta", 4}}); }
  void record(sim::LogRow& row) const noexcept { row.put(last_ref_, last_model_, last_tau_, Eigen::Vector4d(mrac_.parameters())); }

 private:
  WheelControlOptions opt_;
  double radius_, floor_;
  WheelSpeedMrac mrac_;
  WheelPi pi_;
  double last_ref_ = 0.0, last_model_ = 0.0, last_tau_ = 0.0;
};

}  // namespace mobman

namespace mobman::options {
template <>
struct EnumNames<WheelControlKind> {
  static constexpr std::pair<WheelControlKind, const char*> values[] = {
      {WheelControlKind::kMrac, "mrac"}, {WheelControlKind::kFrozen, "frozen"}, {WheelControlKind::kPi, "pi"}};
};
template <>
struct EnumNames<WheelReferenceKind> {
  static constexpr std::pair<WheelReferenceKind, const char*> values[] = {{WheelReferenceKind::kSpeed, "speed"},
                                                                          {WheelReferenceKind::kSlip, "slip"}};
};
}  // namespace mobman::options
