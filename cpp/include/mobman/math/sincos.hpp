#pragma once
// Sine and cosine of every joint angle at once: the first step of every
// kinematics and dynamics kernel, and on this kind of machine the dearest
// (libm's sin and cos take ~5 ns each and cannot be vectorised; 7 pairs cost
// more than the rest of forward kinematics).
//
// Method (FreeBSD msun, e_rem_pio2.c / k_sin.c / k_cos.c): reduce x to
// r = x - n pi/2, |r| <= pi/4, with pi/2 split in three parts (Cody-Waite,
// r kept as a double-double y0 + y1), evaluate the minimax polynomials of sin
// and cos on [-pi/4, pi/4] (error < 1 ulp) and select by the quadrant n mod 4.
// The loop is branch-free so that the compiler vectorises it. Absolute error
// <= 2.3e-16 against the correctly rounded values for |x| <= kSinCosReduced
// (tested); larger |x| (tens of thousands of turns, never a joint angle)
// falls back to std::sin/std::cos. Non-finite input is the caller's error
// (checked at the Python boundary); it gives NaN as libm does.
#include <cmath>

namespace mobman {

// |x| up to which the three-part reduction is exact enough (n * pio2_1 exact:
// pio2_1 has 33 significant bits, n < 2^17).
inline constexpr double kSinCosReduced = 1.0e5;

namespace detail {

// sin and cos of one angle, |x| <= kSinCosReduced, without a branch and in
// plain double arithmetic (no integer lanes), so that a loop of it vectorises.
inline void sincos_reduced(double x, double& s, double& c) noexcept {
  constexpr double invpio2 = 6.36619772367581382433e-01;  // 2/pi
  constexpr double pio2_1 = 1.57079632673412561417e+00;   // first 33 bits of pi/2
  constexpr double pio2_2 = 6.07710050630396597660e-11;   // next 33 bits
  constexpr double pio2_2t = 2.02226624879595063154e-21;  // pi/2 - pio2_1 - pio2_2
  constexpr double shift = 0x1.8p52;  // x + shift - shift rounds x to the nearest integer
  const double fn = (x * invpio2 + shift) - shift;  // nearest integer n to 2x/pi
  // r = x - n pi/2 as y0 + y1 (e_rem_pio2.c, second iteration).
  const double r0 = x - fn * pio2_1;
  double w = fn * pio2_2;
  const double r1 = r0 - w;
  w = fn * pio2_2t - ((r0 - r1) - w);
  const double y0 = r1 - w;
  const double y1 = (r1 - y0) - w;
  // k_sin.c / k_cos.c kernels on [-pi/4, pi/4] with the tail y1.
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double z = y0 * y0, zz = z * z;
  const double rs = S2 + z * (S3 + z * S4) + z * zz * (S5 + z * S6);
  const double v = z * y0;
  const double sr = y0 - ((z * (0.5 * y1 - v * rs) - y1) - v * S1);
  const double rc = z * (C1 + z * (C2 + z * C3)) + zz * zz * (C4 + z * (C5 + z * C6));
  const double hz = 0.5 * z, wc = 1.0 - hz;
  const double cr = wc + (((1.0 - wc) - hz) + (z * rc - y0 * y1));
  // x = r + n pi/2: sin x = a sin r + b cos r, cos x = a cos r - b sin r with
  // (a, b) = (cos, sin)(n pi/2). With m = n - 4 round(n/4) in {-2..2}, exactly
  // a = 1 - |m| and b = m (2 - |m|); the products by 0 and +-1 are exact.
  const double m = fn - 4.0 * ((0.25 * fn + shift) - shift);
  const double am = std::abs(m);
  const double a = 1.0 - am, b = m * (2.0 - am);
  s = a * sr + b * cr;
  c = a * cr - b * sr;
}

}  // namespace detail

// s[i] = sin(q[i]), c[i] = cos(q[i]) for i < n.
inline void sincos_all(const double* q, int n, double* s, double* c) noexcept {
  for (int i = 0; i < n; ++i) detail::sincos_reduced(q[i], s[i], c[i]);
  for (int i = 0; i < n; ++i) {
    if (!(std::abs(q[i]) <= kSinCosReduced)) {  // rare: libm's full reduction
      s[i] = std::sin(q[i]);
      c[i] = std::cos(q[i]);
    }
  }
}

}  // namespace mobman
