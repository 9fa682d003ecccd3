#pragma once
/// @file motion.hpp
/// @brief Twists (spatial motion vectors) ordered (ω, v) as in the book, and the Lie bracket ad.

#include "spindle/spatial/types.hpp"

namespace spindle {

/// A twist V = (ω, v): angular velocity ω [rad/s] and linear velocity v [m/s] of the point
/// at the origin of the frame it is expressed in. The frame is not stored: the variable name says
/// it (`v_body`, `v_world`). Also used for accelerations (rad/s², m/s²) and screw axes.
struct Motion {
  Vector3 w = Vector3::Zero();  ///< angular part ω
  Vector3 v = Vector3::Zero();  ///< linear part v

  Motion() = default;
  Motion(const Vector3& w_, const Vector3& v_) : w(w_), v(v_) {}
  explicit Motion(const Vector6& x) : w(x.head<3>()), v(x.tail<3>()) {}

  static Motion Zero() { return Motion(); }

  Vector6 toVector() const {
    Vector6 x;
    x << w, v;
    return x;
  }

  Motion operator+(const Motion& o) const { return {w + o.w, v + o.v}; }
  Motion operator-(const Motion& o) const { return {w - o.w, v - o.v}; }
  Motion operator-() const { return {-w, -v}; }
  Motion operator*(double s) const { return {w * s, v * s}; }
  Motion& operator+=(const Motion& o) {
    w += o.w;
    v += o.v;
    return *this;
  }
  Motion& operator-=(const Motion& o) {
    w -= o.w;
    v -= o.v;
    return *this;
  }

  /// Lie bracket ad_this(m) = [this, m] = (ω × ω_m, ω × v_m + v × ω_m).
  Motion cross(const Motion& m) const { return {w.cross(m.w), w.cross(m.v) + v.cross(m.w)}; }
};

inline Motion operator*(double s, const Motion& m) { return m * s; }

/// The 6×6 matrix ad_V with ad_V X = [V, X] (book: ad_V = [[ω], 0; [v], [ω]]).
inline Matrix6 adMatrix(const Motion& V) {
  Matrix6 a = Matrix6::Zero();
  a.topLeftCorner<3, 3>() = skew(V.w);
  a.bottomLeftCorner<3, 3>() = skew(V.v);
  a.bottomRightCorner<3, 3>() = skew(V.w);
  return a;
}

}  // namespace spindle
