#pragma once
// Angles: the one wrap of the library and its constants [rad].
#include <cmath>

namespace mobman {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;

// a wrapped into (-pi, pi]. Exact for |a| < 4 pi (the subtraction of 2 pi n
// is exact there, Sterbenz), to rounding for larger |a| (<< 1e15).
inline double wrap_angle(double a) noexcept {
  a -= kTwoPi * std::nearbyint(a * (1.0 / kTwoPi));
  return a <= -kPi ? a + kTwoPi : (a > kPi ? a - kTwoPi : a);
}

}  // namespace mobman
