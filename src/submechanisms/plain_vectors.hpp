#pragma once
// Plain 3-vectors, 3×3 matrices and twists for the hot paths of the closed-form leg modules
// (2-SPRR+1U, 2-SPU+1U), and an atan2 without glibc's rounding-mode switches (internal header).

#include <array>
#include <cmath>
#include <limits>

#include "spindle/spatial/types.hpp"

namespace spindle::detail {

// The closure's hot path computes in these plain 3-vectors, 3×3 matrices (by rows) and twists:
// Eigen vectorises a Vector3 as a packet and a scalar, and a cross product's coefficients, written
// one by one and read back as a packet, stall store forwarding at nearly every step of the long
// dependent chains below. Same formulas as Eigen's (and detail::'s) for the same operations.
struct V3 {
  double x = 0.0, y = 0.0, z = 0.0;
  V3() = default;
  constexpr V3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}
  explicit V3(const Vector3& v) : x(v[0]), y(v[1]), z(v[2]) {}
};
[[gnu::always_inline]] inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
[[gnu::always_inline]] inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
[[gnu::always_inline]] inline V3 operator*(double s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
[[gnu::always_inline]] inline double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
[[gnu::always_inline]] inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

struct M3 {
  V3 r0, r1, r2;  // rows
  M3() = default;
  M3(const V3& a, const V3& b, const V3& c) : r0(a), r1(b), r2(c) {}
  explicit M3(const Matrix3& m)
      : r0(m(0, 0), m(0, 1), m(0, 2)), r1(m(1, 0), m(1, 1), m(1, 2)), r2(m(2, 0), m(2, 1), m(2, 2)) {}
};
[[gnu::always_inline]] inline V3 operator*(const M3& m, const V3& v) {
  return {dot(m.r0, v), dot(m.r1, v), dot(m.r2, v)};
}
/// Mᵀ v.
[[gnu::always_inline]] inline V3 transposeTimes(const M3& m, const V3& v) {
  return v.x * m.r0 + v.y * m.r1 + v.z * m.r2;
}
[[gnu::always_inline]] inline M3 operator*(const M3& a, const M3& b) {
  return {transposeTimes(b, a.r0), transposeTimes(b, a.r1), transposeTimes(b, a.r2)};
}

/// Rot(a, θ) for the unit axis a from c = cos θ and s = sin θ (Eigen's AngleAxis formula).
[[gnu::always_inline]] inline M3 rotation(const V3& a, double c, double s) {
  const V3 sa = s * a;
  const V3 ca = (1.0 - c) * a;
  return {{ca.x * a.x + c, ca.x * a.y - sa.z, ca.x * a.z + sa.y},
          {ca.x * a.y + sa.z, ca.y * a.y + c, ca.y * a.z - sa.x},
          {ca.x * a.z - sa.y, ca.y * a.z + sa.x, ca.z * a.z + c}};
}
/// Rot(a, θ) x for the unit axis a, from cos θ and sin θ (Rodrigues).
[[gnu::always_inline]] inline V3 rotate(const V3& a, double c, double s, const V3& x) {
  return c * x + s * cross(a, x) + ((1.0 - c) * dot(a, x)) * a;
}

/// A twist (angular, linear at the base origin) and the operations of detail:: on Motion.
struct Twist {
  V3 w, v;
};
[[gnu::always_inline]] inline Twist operator+(const Twist& a, const Twist& b) { return {a.w + b.w, a.v + b.v}; }
[[gnu::always_inline]] inline Twist operator*(double s, const Twist& a) { return {s * a.w, s * a.v}; }
/// The motion cross product a ×ₘ b.
[[gnu::always_inline]] inline Twist cross(const Twist& a, const Twist& b) {
  return {cross(a.w, b.w), cross(a.w, b.v) + cross(a.v, b.w)};
}
[[gnu::always_inline]] inline Twist revoluteTwist(const V3& w, const V3& p) { return {w, cross(p, w)}; }
[[gnu::always_inline]] inline V3 pointVelocity(const Twist& V, const V3& p) { return V.v + cross(V.w, p); }

// atan2 without glibc's, which saves and restores the rounding mode (stmxcsr/ldmxcsr, where
// perf finds half of its time): the six angles of q took a fifth of the closure. This one reduces
// to t = min(|x|, |y|)/max(|x|, |y|) ∈ [0, 1] and takes atan t = atan c + atan u with c = k/8
// nearest to t and u = (t − c)/(1 + t c), |u| ≤ 1/16, from the odd Taylor series of atan u to u¹³
// (the next term is below 1e-18 u), carrying u's rounding error and the low parts of the
// tabulated constants: within 0.9 ulp of the exact value (glibc's: 0.52 ulp; of 10⁸ random
// arguments 0.4 % give a result one ulp from glibc's). It needs a fused multiply-add in hardware;
// without one, and for zeros, infinities and NaN, it is std::atan2.
//
// kAngleBase[b][k] = (hi, lo) of atan c, π/2 − atan c, π − atan c, π/2 + atan c for c = k/8 (b: the
// octant's reflection: |y| > |x| adds 1, x < 0 adds 2), computed to 50 digits.
struct HiLo {
  double hi;
  double lo;
};
inline constexpr std::array<std::array<HiLo, 9>, 4> kAngleBase = {{
    // atan c
    {{{0.0, 0.0},
      {0.12435499454676144, -3.1253241424539383e-18},
      {0.24497866312686414, 1.0698755618734451e-17},
      {0.35877067027057225, -2.4623815582638635e-17},
      {0.4636476090008061, 2.2698777452961687e-17},
      {0.5585993153435624, -5.4556305485916264e-18},
      {0.6435011087932844, 1.5834785051444286e-17},
      {0.7188299996216245, -2.1478388444456983e-17},
      {0.7853981633974483, 3.061616997868383e-17}}},
    // π/2 − atan c
    {{{1.5707963267948966, 6.123233995736766e-17},
      {1.446441332248135, 9.211323971545052e-17},
      {1.3258176636680326, -8.824429373951136e-17},
      {1.2120256565243244, 3.034500430874847e-17},
      {1.1071487177940904, 9.40447137356638e-17},
      {1.0121970114513341, 6.668797050595929e-17},
      {0.9272952180016122, 4.5397554905923374e-17},
      {0.8519663271732721, -2.831157406069101e-17},
      {0.7853981633974483, 3.061616997868383e-17}}},
    // π − atan c
    {{{3.141592653589793, 1.2246467991473532e-16},
      {3.017237659043032, -6.869902525221314e-17},
      {2.896613990462929, 1.950326511428876e-16},
      {2.782821983319221, 9.157734426611613e-17},
      {2.677945044588987, 1.5527705369303147e-16},
      {2.5829933382462307, 1.2792031046332694e-16},
      {2.498091544796509, -4.392407599224622e-18},
      {2.4227626539681686, 1.439430683591923e-16},
      {2.356194490192345, 9.184850993605148e-17}}},
    // π/2 + atan c
    {{{1.5707963267948966, 6.123233995736766e-17},
      {1.695151321341658, 3.0351440199284805e-17},
      {1.8157749899217608, -1.133563127078463e-17},
      {1.9295669970654687, 9.211967560598685e-17},
      {2.0344439357957027, 2.841996617907152e-17},
      {2.129395642138459, 5.577670940877603e-17},
      {2.214297435588181, 1.880894274713276e-16},
      {2.289626326416521, 3.975395151291068e-17},
      {2.356194490192345, 9.184850993605148e-17}}},
}};

/// Sign of u in the octant's reflection b of kAngleBase.
inline constexpr std::array<double, 4> kOctantSign = {1.0, -1.0, -1.0, 1.0};

// Branch-free (min/max, table lookups, copysign) and inlined: its arguments are random in the
// closures, where every data-dependent branch mispredicts half of the time, and the closures'
// six calls are independent and can overlap.
[[gnu::always_inline]] inline double angleOf(double y, double x) {
#if defined(__FP_FAST_FMA)
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  if (!(std::max(ax, ay) < std::numeric_limits<double>::infinity()) || (ax == 0.0 && ay == 0.0)) {
    return std::atan2(y, x);
  }
  const bool swap = ay > ax;
  const double num = std::min(ax, ay);
  const double den = std::max(ax, ay);
  const int k = static_cast<int>(8.0 * (num / den) + 0.5);
  const double c = 0.125 * k;
  // u = (num − c den)/(den + c num). The numerator cancels: num − c den exactly as nn + nn_lo
  // (c den = ph − nn_lo exactly, num − ph exact by Sterbenz); u_lo is the quotient's error.
  const double ph = c * den;
  const double nn = num - ph;
  const double nn_lo = -std::fma(c, den, -ph);
  const double dd = std::fma(c, num, den);
  // u by the reciprocal: one division, and not in series with a second one; u's rounding error
  // (now up to about an ulp) is the exact residual over dd, which the reciprocal's relative
  // error of 1e-16 leaves accurate far beyond the result's ulp.
  const double inv_dd = 1.0 / dd;
  const double u = nn * inv_dd;
  const double u_lo = (std::fma(-u, dd, nn) + nn_lo) * inv_dd;
  const double s = u * u;
  const double q =
      -1.0 / 3.0 + s * (1.0 / 5.0 + s * (-1.0 / 7.0 + s * (1.0 / 9.0 + s * (-1.0 / 11.0 + s * (1.0 / 13.0)))));
  const int b = (swap ? 1 : 0) + (x < 0.0 ? 2 : 0);
  const double sign = kOctantSign[b];
  const double v = sign * u;
  const double v_lo = sign * (u_lo + u * (s * q));
  // hi + v exactly as r0 + e0 (Fast2Sum: |hi| ≥ |v|), then the small terms.
  const double hi = kAngleBase[b][k].hi;
  const double r0 = hi + v;
  const double e0 = (hi - r0) + v;
  const double r = r0 + (e0 + (kAngleBase[b][k].lo + v_lo));
  return std::copysign(r, y);  // r ≥ 0
#else
  return std::atan2(y, x);
#endif
}

}  // namespace spindle::detail
