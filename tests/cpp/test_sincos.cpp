// sincos_all (math/sincos.hpp) against long-double libm: absolute error of
// at most ~1 ulp of 1 everywhere, libm fallback for huge angles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "mobman/math/sincos.hpp"

namespace mobman {
namespace {

double max_error(const std::vector<double>& x) {
  std::vector<double> s(x.size()), c(x.size());
  sincos_all(x.data(), static_cast<int>(x.size()), s.data(), c.data());
  long double e = 0.0L;
  for (size_t i = 0; i < x.size(); ++i) {
    e = std::max(e, std::fabs(s[i] - std::sin(static_cast<long double>(x[i]))));
    e = std::max(e, std::fabs(c[i] - std::cos(static_cast<long double>(x[i]))));
  }
  return static_cast<double>(e);
}

TEST(SinCos, JointRangeIsAccurate) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-7.0, 7.0);
  std::vector<double> x(200000);
  for (double& v : x) v = u(rng);
  EXPECT_LT(max_error(x), 2.3e-16);
}

TEST(SinCos, NearMultiplesOfHalfPiAndTinyAngles) {
  std::vector<double> x;
  for (int k = -64; k <= 64; ++k)
    for (int d = -3; d <= 3; ++d) x.push_back(std::nextafter(k * M_PI_2, d > 0 ? 1e9 : -1e9) + d * 1e-15);
  for (int e = 0; e < 1070; e += 7) x.push_back(std::ldexp(1.0, -e)), x.push_back(-std::ldexp(1.0, -e));
  x.push_back(0.0);
  x.push_back(-0.0);
  EXPECT_LT(max_error(x), 2.3e-16);
}

TEST(SinCos, LargeAnglesUpToTheReductionBoundAndBeyond) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-kSinCosReduced, kSinCosReduced), w(-1e12, 1e12);
  std::vector<double> x(100000);
  for (size_t i = 0; i < x.size(); ++i) x[i] = i % 10 ? u(rng) : w(rng);  // some take the libm path
  x.push_back(kSinCosReduced);
  x.push_back(std::nextafter(kSinCosReduced, 1e300));
  EXPECT_LT(max_error(x), 2.3e-16);
}

TEST(SinCos, NonFiniteGivesNan) {
  const double x[3] = {NAN, INFINITY, -INFINITY};
  double s[3], c[3];
  sincos_all(x, 3, s, c);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i]));
}

}  // namespace
}  // namespace mobman
