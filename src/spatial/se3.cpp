#include "spindle/spatial/se3.hpp"

#include <cmath>

namespace spindle {

Matrix3 expSO3(const Vector3& w) {
  const double t2 = w.squaredNorm();
  const double t = std::sqrt(t2);
  // Series below the threshold where 1 - cos(t) loses precision.
  const bool series = t < 1e-4;
  const double a = series ? 1.0 - t2 / 6.0 : std::sin(t) / t;
  const double b = series ? 0.5 - t2 / 24.0 : (1.0 - std::cos(t)) / t2;
  const Matrix3 W = skew(w);
  return Matrix3::Identity() + a * W + b * W * W;
}

Vector3 logSO3(const Matrix3& R) {
  const double c = std::max(-1.0, std::min(1.0, 0.5 * (R.trace() - 1.0)));
  const Vector3 s = unskew(R);  // = sin(t) * axis
  // atan2 rather than acos: acos loses half the digits near t = 0 and t = π.
  const double t = std::atan2(s.norm(), c);
  if (t < 1e-4) return (1.0 + t * t / 6.0) * s;
  if (M_PI - t > 1e-4) return (t / std::sin(t)) * s;
  // Near π the antisymmetric part vanishes; read the axis from the symmetric part
  // R + Rᵀ = 2 cos t 1 + 2 (1 - cos t) a aᵀ, and fix its sign with s.
  const Matrix3 B = 0.5 * (R + R.transpose()) - c * Matrix3::Identity();
  int k = 0;
  B.diagonal().maxCoeff(&k);
  Vector3 a = B.col(k) / std::sqrt(std::max(B(k, k), 1e-300));
  a.normalize();
  if (a.dot(s) < 0.0) a = -a;
  return t * a;
}

SE3 expSE3(const Motion& V) {
  const double t2 = V.w.squaredNorm();
  const double t = std::sqrt(t2);
  const Matrix3 W = skew(V.w);
  const Matrix3 R = expSO3(V.w);
  // Left Jacobian of SO(3): Jl = 1 + (1-cos t)/t² W + (t - sin t)/t³ W².
  const bool series = t < 1e-4;
  const double b = series ? 0.5 - t2 / 24.0 : (1.0 - std::cos(t)) / t2;
  const double c = series ? 1.0 / 6.0 - t2 / 120.0 : (t - std::sin(t)) / (t2 * t);
  const Matrix3 Jl = Matrix3::Identity() + b * W + c * W * W;
  return {R, Jl * V.v};
}

Motion logSE3(const SE3& T) {
  const Vector3 w = logSO3(T.R);
  const double t2 = w.squaredNorm();
  const double t = std::sqrt(t2);
  const Matrix3 W = skew(w);
  // Inverse of the left Jacobian: 1 - W/2 + (1/t² - cot(t/2)/(2t)) W². The cotangent form stays
  // accurate up to t = π, where (1 + cos t)/sin t is 0/0.
  const double d = t < 1e-4 ? 1.0 / 12.0 + t2 / 720.0 : 1.0 / t2 - 1.0 / (2.0 * t * std::tan(0.5 * t));
  const Matrix3 Jinv = Matrix3::Identity() - 0.5 * W + d * W * W;
  return {w, Jinv * T.p};
}

Matrix3 rotationFromRPY(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vector3::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3::UnitY()) *
          Eigen::AngleAxisd(roll, Vector3::UnitX()))
      .toRotationMatrix();
}

}  // namespace spindle
