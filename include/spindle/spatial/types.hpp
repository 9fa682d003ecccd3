#pragma once
/// @file types.hpp
/// @brief Fixed-size Eigen aliases used throughout spindle.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace spindle {

using Vector3 = Eigen::Vector3d;                            ///< a point, direction or 3-vector part
using Vector6 = Eigen::Matrix<double, 6, 1>;                ///< a twist (ω, v) or wrench (n, f) as numbers
using Matrix3 = Eigen::Matrix3d;                            ///< a rotation or rotational inertia
using Matrix6 = Eigen::Matrix<double, 6, 6>;                ///< a spatial operator (Ad, ad, inertia)
using VectorX = Eigen::VectorXd;                            ///< a coordinate vector (q, v, y, u, τ, ...)
using MatrixX = Eigen::MatrixXd;                            ///< a dense matrix (M, G, H_y, ...)
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;  ///< a frame Jacobian, 6 rows (ω, v)
using Quaternion = Eigen::Quaterniond;                      ///< a unit quaternion, Eigen's (x, y, z, w)

/// Skew-symmetric matrix [a] such that [a] b = a × b (book eq. 6.3); same units as a.
inline Matrix3 skew(const Vector3& a) {
  Matrix3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

/// Inverse of skew() for a skew-symmetric matrix (uses the antisymmetric part).
inline Vector3 unskew(const Matrix3& s) {
  return 0.5 * Vector3(s(2, 1) - s(1, 2), s(0, 2) - s(2, 0), s(1, 0) - s(0, 1));
}

}  // namespace spindle
