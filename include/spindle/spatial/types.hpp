#pragma once
/// @file types.hpp
/// @brief Fixed-size Eigen aliases used throughout spindle.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace spindle {

using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Quaternion = Eigen::Quaterniond;

/// Skew-symmetric matrix [a] such that [a] b = a × b (book eq. 6.3).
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
