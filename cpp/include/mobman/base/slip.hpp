#pragma once
// Wheel slip (docs/traction.md, "Slip"). Frame: the wheel's, x along its
// heading, y to its left; v_x, v_y the velocity of the contact point's
// carrier (the hub) in that frame, R omega the wheel's circumferential speed.
//
// Longitudinal slip ratio (Burckhardt's; in [-1, 1] while R omega and v_x
// have the same sign, in [-2, 2] otherwise):
//   kappa = (R omega - v_x) / max(|R omega|, |v_x|, v_floor).
// At standstill (omega = v_x = 0) the textbook denominator max(|R omega|,
// |v_x|) is 0: the floor v_floor > 0 regularises it, so kappa = 0 there and
// near standstill kappa grows linearly with the slip speed R omega - v_x
// (a tyre's brush model at crawling speed) instead of dividing by ~0.
// Lateral slip: the slip angle alpha = atan(-v_y / max(|v_x|, v_floor)),
// in (-pi/2, pi/2), positive when the hub moves to the wheel's right (the
// lateral force it causes is along +y); the same floor keeps it finite at
// standstill. noexcept, header-only.
#include <algorithm>
#include <cmath>

namespace mobman {

inline double longitudinal_slip(double rolling_speed, double v_x, double v_floor) noexcept {
  return (rolling_speed - v_x) / std::max({std::abs(rolling_speed), std::abs(v_x), v_floor});
}

inline double slip_angle(double v_x, double v_y, double v_floor) noexcept {
  return std::atan(-v_y / std::max(std::abs(v_x), v_floor));
}

// The speed of the contact patch sliding over the road [m/s] (UniTire's
// sliding speed, which lowers its friction coefficient).
inline double sliding_speed(double rolling_speed, double v_x, double v_y) noexcept {
  const double dx = rolling_speed - v_x;
  return std::sqrt(dx * dx + v_y * v_y);
}

}  // namespace mobman
