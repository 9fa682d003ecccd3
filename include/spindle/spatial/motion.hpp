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

  /// The zero twist.
  Motion() = default;
  /// From angular part w_ [rad/s] and linear part v_ [m/s], in the same frame.
  Motion(const Vector3& w_, const Vector3& v_) : w(w_), v(v_) {}
  /// From the 6-vector (ω, v), angular part first.
  explicit Motion(const Vector6& x) : w(x.head<3>()), v(x.tail<3>()) {}

  /// The zero twist.
  static Motion Zero() { return Motion(); }

  /// The 6-vector (ω, v), angular part first.
  Vector6 toVector() const {
    Vector6 x;
    x << w, v;
    return x;
  }

  /// Sum of two twists expressed in the same frame.
  Motion operator+(const Motion& o) const { return {w + o.w, v + o.v}; }
  /// Difference of two twists expressed in the same frame.
  Motion operator-(const Motion& o) const { return {w - o.w, v - o.v}; }
  /// The opposite twist.
  Motion operator-() const { return {-w, -v}; }
  /// Both parts scaled by s (e.g. a unit screw axis times a joint rate).
  Motion operator*(double s) const { return {w * s, v * s}; }
  /// Adds a twist expressed in the same frame.
  Motion& operator+=(const Motion& o) {
    w += o.w;
    v += o.v;
    return *this;
  }
  /// Subtracts a twist expressed in the same frame.
  Motion& operator-=(const Motion& o) {
    w -= o.w;
    v -= o.v;
    return *this;
  }

  /// Lie bracket ad_this(m) = [this, m] = (ω × ω_m, ω × v_m + v × ω_m); both twists in the same
  /// frame, the result in it too.
  Motion cross(const Motion& m) const { return {w.cross(m.w), w.cross(m.v) + v.cross(m.w)}; }
};

/// s · m, the same as m * s.
inline Motion operator*(double s, const Motion& m) { return m * s; }

/// The 6×6 matrix ad_V with ad_V X = [V, X] (book: ad_V = [[ω], 0; [v], [ω]]), in the frame V
/// is expressed in.
inline Matrix6 adMatrix(const Motion& V) {
  Matrix6 a = Matrix6::Zero();
  a.topLeftCorner<3, 3>() = skew(V.w);
  a.bottomLeftCorner<3, 3>() = skew(V.v);
  a.bottomRightCorner<3, 3>() = skew(V.w);
  return a;
}

}  // namespace spindle
