#pragma once
/// @file force.hpp
/// @brief Wrenches (spatial force vectors) ordered (n, f) as in the book, and the dual bracket ad*.

#include "spindle/spatial/motion.hpp"

namespace spindle {

/// A wrench W = (n, f): moment n [N m] about the origin of the frame it is expressed in, and force
/// f [N]. Dual to Motion: the power is W·V = n·ω + f·v.
struct Force {
  Vector3 n = Vector3::Zero();  ///< moment about the frame origin
  Vector3 f = Vector3::Zero();  ///< force

  Force() = default;
  Force(const Vector3& n_, const Vector3& f_) : n(n_), f(f_) {}
  explicit Force(const Vector6& x) : n(x.head<3>()), f(x.tail<3>()) {}

  static Force Zero() { return Force(); }

  Vector6 toVector() const {
    Vector6 x;
    x << n, f;
    return x;
  }

  Force operator+(const Force& o) const { return {n + o.n, f + o.f}; }
  Force operator-(const Force& o) const { return {n - o.n, f - o.f}; }
  Force operator-() const { return {-n, -f}; }
  Force operator*(double s) const { return {n * s, f * s}; }
  Force& operator+=(const Force& o) {
    n += o.n;
    f += o.f;
    return *this;
  }
  Force& operator-=(const Force& o) {
    n -= o.n;
    f -= o.f;
    return *this;
  }

  /// Power W·V [W].
  double dot(const Motion& m) const { return n.dot(m.w) + f.dot(m.v); }
};

/// ad*_V W = −ad_Vᵀ W: the rate of change of a wrench (momentum) carried by a body moving with V.
/// Equals (ω × n + v × f, ω × f). This is Featherstone's V ×* W.
inline Force crossDual(const Motion& V, const Force& W) {
  return {V.w.cross(W.n) + V.v.cross(W.f), V.w.cross(W.f)};
}

}  // namespace spindle
