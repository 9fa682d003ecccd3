#include "spindle/spatial/inertia.hpp"

namespace spindle {

Inertia Inertia::fromMassComInertia(double mass, const Vector3& com, const Matrix3& I_com) {
  const Matrix3 C = skew(com);
  return {mass, mass * com, I_com - mass * C * C};
}

Matrix3 Inertia::inertiaCom() const {
  if (m_ <= 0.0) return I_;
  const Matrix3 H = skew(h_);
  return I_ + H * H / m_;
}

Inertia Inertia::transformedBy(const SE3& T) const {
  // With h' = R h + m p: I'_o = R I_o Rᵀ − ([Rh][p] + [p][Rh] + m [p]²), expanded with
  // [a][b] = b aᵀ − (a·b) 1; no division by m, so massless bodies stay exact.
  const Vector3 Rh = T.R * h_;
  const Vector3& p = T.p;
  Matrix3 I = T.R * I_ * T.R.transpose();
  I.noalias() -= p * Rh.transpose() + Rh * p.transpose() + m_ * (p * p.transpose());
  I.diagonal().array() += 2.0 * Rh.dot(p) + m_ * p.squaredNorm();
  return {m_, Rh + m_ * p, I};
}

Matrix6 Inertia::matrix() const {
  Matrix6 M;
  const Matrix3 H = skew(h_);
  M.topLeftCorner<3, 3>() = I_;
  M.topRightCorner<3, 3>() = H;
  M.bottomLeftCorner<3, 3>() = -H;
  M.bottomRightCorner<3, 3>() = m_ * Matrix3::Identity();
  return M;
}

}  // namespace spindle
