// The inline sine/cosine of the joint kinematics (src/spatial/sin_cos.hpp) against the 64-bit
// mantissa long-double sinl/cosl, in units in the last place of the double result.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "../../src/spatial/sin_cos.hpp"

namespace {

// |computed − exact| in ulps of the exact value rounded to double.
double ulpError(double computed, long double exact) {
  const double rounded = static_cast<double>(exact);
  const double ulp = std::nextafter(std::abs(rounded), std::numeric_limits<double>::infinity()) - std::abs(rounded);
  return static_cast<double>(std::abs(static_cast<long double>(computed) - exact) / ulp);
}

struct Worst {
  double sin = 0.0;
  double cos = 0.0;
};

Worst worstOn(double range, int samples, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> dist(-range, range);
  Worst w;
  for (int i = 0; i < samples; ++i) {
    const double x = dist(gen);
    double s = 0.0;
    double c = 0.0;
    spindle::detail::sinCos(x, s, c);
    w.sin = std::max(w.sin, ulpError(s, sinl(static_cast<long double>(x))));
    w.cos = std::max(w.cos, ulpError(c, cosl(static_cast<long double>(x))));
  }
  return w;
}

}  // namespace

TEST(SinCos, WithinTwoUlpOnJointAngles) {
  // Joint angles: within a turn or two, where the reduction subtracts at most a few π/2.
  for (const double range : {std::numbers::pi / 4, 4.0, 100.0}) {
    const Worst w = worstOn(range, 200000, 11);
    EXPECT_LE(w.sin, 2.0) << "range " << range;
    EXPECT_LE(w.cos, 2.0) << "range " << range;
  }
}

TEST(SinCos, WithinThreeUlpUpToTheFallbackBound) {
  const Worst w = worstOn(1.0e5, 200000, 12);
  EXPECT_LE(w.sin, 3.0);
  EXPECT_LE(w.cos, 3.0);
}

TEST(SinCos, QuadrantBoundariesAndZeros) {
  // Near multiples of π/4 the quadrant changes and, at multiples of π/2, one of the two results is
  // a tiny number that only an accurate reduction gets right relative to its own size.
  for (int k = -16; k <= 16; ++k) {
    const double centre = k * (std::numbers::pi / 4);
    double x = centre;
    for (int step = 0; step < 4; ++step) x = std::nextafter(x, -1e9);
    for (int step = 0; step < 9; ++step, x = std::nextafter(x, 1e9)) {
      double s = 0.0;
      double c = 0.0;
      spindle::detail::sinCos(x, s, c);
      EXPECT_LE(ulpError(s, sinl(static_cast<long double>(x))), 2.0) << "x = " << x;
      EXPECT_LE(ulpError(c, cosl(static_cast<long double>(x))), 2.0) << "x = " << x;
    }
  }
  double s = 1.0;
  double c = 0.0;
  spindle::detail::sinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

TEST(SinCos, FallsBackToTheLibraryOutsideItsRange) {
  for (const double x : {1.0e5 + 1.0, -3.0e7, 1.0e300}) {
    double s = 0.0;
    double c = 0.0;
    spindle::detail::sinCos(x, s, c);
    EXPECT_EQ(s, std::sin(x)) << x;
    EXPECT_EQ(c, std::cos(x)) << x;
  }
  for (const double x : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity()}) {
    double s = 0.0;
    double c = 0.0;
    spindle::detail::sinCos(x, s, c);
    EXPECT_TRUE(std::isnan(s)) << x;
    EXPECT_TRUE(std::isnan(c)) << x;
  }
}
