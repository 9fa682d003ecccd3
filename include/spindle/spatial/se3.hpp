#pragma once
/// @file se3.hpp
/// @brief Rigid transformations SE(3), their adjoint maps and the exponential/logarithm.

#include "spindle/spatial/force.hpp"
#include "spindle/spatial/motion.hpp"

namespace spindle {

/// A rigid transformation ᵃT_b = (R, p): the pose of frame b in frame a.
/// A point with coordinates x_b in b has coordinates x_a = R x_b + p in a.
struct SE3 {
  Matrix3 R = Matrix3::Identity();  ///< rotation ᵃR_b
  Vector3 p = Vector3::Zero();      ///< origin of b in a [m]

  /// The identity (frame b coincides with frame a).
  SE3() = default;
  /// From the rotation ᵃR_b and the origin of b in a [m].
  SE3(const Matrix3& R_, const Vector3& p_) : R(R_), p(p_) {}

  /// The identity transformation.
  static SE3 Identity() { return SE3(); }

  /// ᵃT_b ᵇT_c = ᵃT_c.
  SE3 operator*(const SE3& o) const { return {R * o.R, R * o.p + p}; }
  /// ᵇT_a = (Rᵀ, −Rᵀ p).
  SE3 inverse() const { return {R.transpose(), -(R.transpose() * p)}; }

  /// Applies the transformation to a point: x_a = R x_b + p [m].
  Vector3 act(const Vector3& x) const { return R * x + p; }

  /// The 4×4 homogeneous matrix.
  Eigen::Matrix4d matrix() const {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = R;
    m.topRightCorner<3, 1>() = p;
    return m;
  }

  /// Ad_T V: a twist given in b coordinates, expressed in a (book eq. 6.44 ordering (ω, v)).
  Motion act(const Motion& m) const {
    const Vector3 w = R * m.w;
    return {w, R * m.v + p.cross(w)};
  }
  /// Ad_T⁻¹ V: a twist given in a coordinates, expressed in b.
  Motion actInv(const Motion& m) const { return {R.transpose() * m.w, R.transpose() * (m.v - p.cross(m.w))}; }
  /// Ad_T⁻ᵀ W: a wrench given in b coordinates, expressed in a.
  Force act(const Force& F) const {
    const Vector3 f = R * F.f;
    return {R * F.n + p.cross(f), f};
  }
  /// Ad_Tᵀ W: a wrench given in a coordinates, expressed in b.
  Force actInv(const Force& F) const { return {R.transpose() * (F.n - p.cross(F.f)), R.transpose() * F.f}; }

  /// The 6×6 matrix Ad_T = [R 0; [p]R R].
  Matrix6 adjoint() const {
    Matrix6 a = Matrix6::Zero();
    a.topLeftCorner<3, 3>() = R;
    a.bottomLeftCorner<3, 3>() = skew(p) * R;
    a.bottomRightCorner<3, 3>() = R;
    return a;
  }

  /// True if both ‖R − o.R‖ and ‖p − o.p‖ [m] (Frobenius and Euclidean norms) are at most tol.
  bool isApprox(const SE3& o, double tol = 1e-12) const { return (R - o.R).norm() <= tol && (p - o.p).norm() <= tol; }
};

/// Rotation exponential exp([ω]) (Rodrigues) of a rotation vector ω [rad], exact for all |ω|.
Matrix3 expSO3(const Vector3& w);
/// Rotation logarithm: the rotation vector ω [rad] with |ω| ≤ π and exp([ω]) = R. Robust near 0
/// and near π.
Vector3 logSO3(const Matrix3& R);
/// Screw exponential exp([V]) of a twist V = (ω, v) [rad, m] applied for unit time (book eq. 6.4
/// for a unit screw times q). For a body twist, T exp([V]) moves T along it (see integrate).
SE3 expSE3(const Motion& V);
/// Screw logarithm: the twist V = (ω, v) [rad, m] with expSE3(V) = T and |ω| ≤ π.
Motion logSE3(const SE3& T);
/// Rotation from roll, pitch, yaw [rad] as in URDF's `rpy` (R = Rz(yaw) Ry(pitch) Rx(roll)).
Matrix3 rotationFromRPY(double roll, double pitch, double yaw);

}  // namespace spindle
