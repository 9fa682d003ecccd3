#pragma once
// sin x and cos x of one angle together, inline, for the closed-form loop closures (the lambda's
// crank, the ankle's roll and pitch). glibc's sincos costs about 11–13 ns a call on the benchmark
// machine, most of it saving and restoring the rounding mode; this one about 5 ns in throughput.
// The tree algorithms call it in a separate pass over the revolute joints before their joint
// loop (joint_calc.hpp): inlined into the joint loop itself it made the ABA 15 % slower (measured
// A/B, interleaved), while the pass makes the RNEA 10–13 % faster and leaves the ABA unchanged.
//
// Reduction: x = k π/2 + r, |r| ≤ π/4 (plus rounding), with π/2 split into three parts: the first
// two have 33 significant bits, so k·P1 and k·P2 are exact for |k| < 2²⁰, and x − k·P1 is exact
// by Sterbenz's lemma; the reduction carries about 119 bits of π/2. Then the Taylor series of sin
// to r¹⁷ and of cos to r¹⁶, whose truncation errors at r = π/4 are below 1e-19 and 3e-18. The
// result is within 2 ulp of the exact value, 1.6 measured (tests/spatial/test_sin_cos.cpp measures it
// against glibc's long-double sinl/cosl). Beyond |x| = 10⁵ rad, and for infinities and NaN, it is std::sin and
// std::cos. No fused multiply-add is required: the same code runs in the generic and the native builds.

#include <cmath>
#include <cstdint>
#include <cstring>

namespace spindle::detail {

inline void sinCos(double x, double& s, double& c) {
  if (!(std::abs(x) <= 1.0e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kPiOver2Part1 = 0x1.921fb544p+0;
  constexpr double kPiOver2Part2 = 0x1.0b4611a6p-34;
  constexpr double kPiOver2Part3 = 0x1.3198a2e037073p-69;
  // Adding 1.5·2⁵² rounds to an integer, whose low bits are the quadrant.
  constexpr double kRoundingShift = 0x1.8p52;
  const double shifted = x * kTwoOverPi + kRoundingShift;
  const double k = shifted - kRoundingShift;
  std::uint64_t bits = 0;
  std::memcpy(&bits, &shifted, sizeof bits);
  const unsigned quadrant = static_cast<unsigned>(bits) & 3U;
  const double r = ((x - k * kPiOver2Part1) - k * kPiOver2Part2) - k * kPiOver2Part3;
  const double r2 = r * r;
  // Taylor coefficients (−1)ⁿ/(2n+1)! and (−1)ⁿ/(2n)! in r², in Estrin's form: pairs, then pairs
  // of pairs, so that the chain of dependent multiply-adds is three long instead of seven.
  const double z2 = r2 * r2;
  const double z4 = z2 * z2;
  const double ps = ((-1.0 / 6.0 + r2 * (1.0 / 120.0)) + z2 * (-1.0 / 5040.0 + r2 * (1.0 / 362880.0))) +
                    z4 * ((-1.0 / 39916800.0 + r2 * (1.0 / 6227020800.0)) +
                          z2 * (-1.0 / 1307674368000.0 + r2 * (1.0 / 355687428096000.0)));
  const double pc = ((1.0 / 24.0 + r2 * (-1.0 / 720.0)) + z2 * (1.0 / 40320.0 + r2 * (-1.0 / 3628800.0))) +
                    z4 * ((1.0 / 479001600.0 + r2 * (-1.0 / 87178291200.0)) + z2 * (1.0 / 20922789888000.0));
  const double sin_r = r + r * r2 * ps;
  const double cos_r = 1.0 - 0.5 * r2 + r2 * r2 * pc;
  // Quadrants 1 and 3 swap sine and cosine; the signs follow the quadrant (selects, not branches:
  // joint angles cross π/4 unpredictably).
  const bool swap = (quadrant & 1U) != 0;
  const double sin_abs = swap ? cos_r : sin_r;
  const double cos_abs = swap ? sin_r : cos_r;
  s = (quadrant & 2U) != 0 ? -sin_abs : sin_abs;
  c = ((quadrant + 1U) & 2U) != 0 ? -cos_abs : cos_abs;
}

}  // namespace spindle::detail
