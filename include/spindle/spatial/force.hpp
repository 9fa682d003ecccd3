#pragma once
/// @file force.hpp
/// @brief Wrenches (spatial force vectors) ordered (n, f) as in the book, and the dual bracket ad*.

#include "spindle/spatial/motion.hpp"

namespace spindle {

/// A wrench W = (n, f): moment n [N m] about the origin of the frame it is expressed in, and force
/// f [N]. Dual to Motion: the power is W·V = n·ω + f·v.
struct Force {
  Vector3 n = Vector3::Zero();  ///< moment about the frame origin [N m]
  Vector3 f = Vector3::Zero();  ///< force [N]

  /// The zero wrench.
  Force() = default;
  /// From moment n_ [N m] and force f_ [N], in the same frame.
  Force(const Vector3& n_, const Vector3& f_) : n(n_), f(f_) {}
  /// From the 6-vector (n, f), moment first.
  explicit Force(const Vector6& x) : n(x.head<3>()), f(x.tail<3>()) {}

  /// The zero wrench.
  static Force Zero() { return Force(); }

  /// The 6-vector (n, f), moment first.
  Vector6 toVector() const {
    Vector6 x;
    x << n, f;
    return x;
  }

  /// Sum of two wrenches expressed in the same frame.
  Force operator+(const Force& o) const { return {n + o.n, f + o.f}; }
  /// Difference of two wrenches expressed in the same frame.
  Force operator-(const Force& o) const { return {n - o.n, f - o.f}; }
  /// The opposite wrench (reaction).
  Force operator-() const { return {-n, -f}; }
  /// Both parts scaled by s.
  Force operator*(double s) const { return {n * s, f * s}; }
  /// Adds a wrench expressed in the same frame.
  Force& operator+=(const Force& o) {
    n += o.n;
    f += o.f;
    return *this;
  }
  /// Subtracts a wrench expressed in the same frame.
  Force& operator-=(const Force& o) {
    n -= o.n;
    f -= o.f;
    return *this;
  }

  /// Power W·V = n·ω + f·v [W] with the twist m, both in the same frame.
  double dot(const Motion& m) const { return n.dot(m.w) + f.dot(m.v); }
};

/// ad*_V W = −ad_Vᵀ W: the rate of change of a wrench (momentum) carried by a body moving with V.
/// Equals (ω × n + v × f, ω × f). This is Featherstone's V ×* W. V and W in the same frame.
inline Force crossDual(const Motion& V, const Force& W) { return {V.w.cross(W.n) + V.v.cross(W.f), V.w.cross(W.f)}; }

}  // namespace spindle
