#pragma once
/// @file inertia.hpp
/// @brief Spatial inertia of a rigid body, stored compactly as mass, first moment and rotational
/// inertia about the frame origin.

#include "spindle/spatial/se3.hpp"

namespace spindle {

/// Spatial mass-inertia matrix M_b of a body in its frame b (book eq. 6.54):
///   M_b = [ I_o   m[c] ;  −m[c]   m·1 ]
/// with m the mass [kg], c the centre of mass in b [m], and I_o the rotational inertia about the
/// origin of b [kg m²]. Stored as (m, h = m c, I_o) so that zero-mass bodies and sums are exact.
class Inertia {
 public:
  /// A massless body (all zero).
  Inertia() = default;
  /// From mass m [kg], first moment h = m c [kg m] and rotational inertia I_o about the origin of
  /// b [kg m²], all in b.
  Inertia(double mass, const Vector3& first_moment, const Matrix3& inertia_origin)
      : m_(mass), h_(first_moment), I_(inertia_origin) {}

  /// From mass, centre of mass c (in b) and the rotational inertia I_c about the centre of mass,
  /// with axes parallel to b (parallel-axis theorem, book eq. 6.54). Units kg, m, kg m².
  static Inertia fromMassComInertia(double mass, const Vector3& com, const Matrix3& I_com);
  /// A massless body (all zero).
  static Inertia Zero() { return Inertia(); }

  /// Mass m [kg].
  double mass() const { return m_; }
  /// First moment of mass h = m c [kg m], in b.
  const Vector3& firstMoment() const { return h_; }
  /// Centre of mass c in b [m] (zero for a massless body).
  Vector3 com() const { return m_ > 0.0 ? Vector3(h_ / m_) : Vector3::Zero(); }
  /// Rotational inertia I_o about the origin of b, axes of b [kg m²].
  const Matrix3& inertiaOrigin() const { return I_; }
  /// Rotational inertia about the centre of mass, axes parallel to b [kg m²] (I_o for a massless
  /// body).
  Matrix3 inertiaCom() const;

  /// Momentum M V [N m s, N s] of a body moving with twist V (both in b), as a wrench (angular
  /// momentum about the origin of b first).
  Force operator*(const Motion& V) const { return {I_ * V.w + h_.cross(V.v), m_ * V.v - h_.cross(V.w)}; }
  /// Inertia of two bodies rigidly joined; both must be expressed in the same frame.
  Inertia operator+(const Inertia& o) const { return {m_ + o.m_, h_ + o.h_, I_ + o.I_}; }
  /// Adds the inertia of a body rigidly joined to this one, expressed in the same frame.
  Inertia& operator+=(const Inertia& o) {
    m_ += o.m_;
    h_ += o.h_;
    I_ += o.I_;
    return *this;
  }

  /// The same body's inertia expressed in frame a, given ᵃT_b: Ad_T⁻ᵀ M_b Ad_T⁻¹ (eq. 6.59).
  Inertia transformedBy(const SE3& aTb) const;

  /// The 6×6 matrix [I_o, [h]; −[h], m·1] in b, (ω, v) ordering.
  Matrix6 matrix() const;

  /// Kinetic energy ½ Vᵀ M V [J] of the body moving with twist V in b.
  double kineticEnergy(const Motion& V) const { return 0.5 * (*this * V).dot(V); }

 private:
  double m_ = 0.0;
  Vector3 h_ = Vector3::Zero();
  Matrix3 I_ = Matrix3::Zero();
};

// Inline: the CRBA and the ABA call these once per body.
inline Matrix6 Inertia::matrix() const {
  Matrix6 M;
  const Matrix3 H = skew(h_);
  M.topLeftCorner<3, 3>() = I_;
  M.topRightCorner<3, 3>() = H;
  M.bottomLeftCorner<3, 3>() = -H;
  M.bottomRightCorner<3, 3>() = m_ * Matrix3::Identity();
  return M;
}

inline Inertia Inertia::transformedBy(const SE3& aTb) const {
  // With h' = R h + m p: I'_o = R I_o Rᵀ − ([Rh][p] + [p][Rh] + m [p]²). Expanding [a][b] = b aᵀ −
  // (a·b) 1 and writing w = R h + m p / 2 gives R I_o Rᵀ − (p wᵀ + w pᵀ) + 2 (w·p) 1: no division
  // by m, so massless bodies stay exact. The result is symmetric: six entries are computed.
  const Matrix3& R = aTb.R;
  const Vector3& p = aTb.p;
  const Vector3 Rh = R * h_;
  const Vector3 w = Rh + (0.5 * m_) * p;
  const double t = 2.0 * w.dot(p);
  Matrix3 A;
  A.noalias() = R * I_;
  // (A Rᵀ)(r, c) = A.row(r) · R.row(c)
  const auto entry = [&](int r, int c) {
    return A(r, 0) * R(c, 0) + A(r, 1) * R(c, 1) + A(r, 2) * R(c, 2) - p[r] * w[c] - w[r] * p[c];
  };
  const double i01 = entry(0, 1);
  const double i02 = entry(0, 2);
  const double i12 = entry(1, 2);
  Matrix3 I;
  I << entry(0, 0) + t, i01, i02, i01, entry(1, 1) + t, i12, i02, i12, entry(2, 2) + t;
  return {m_, Rh + m_ * p, I};
}

}  // namespace spindle
