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

}  // namespace spindle
