#pragma once
// Small geometric and naming helpers shared by the analytical modules (internal header).

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "../spatial/sin_cos.hpp"
#include "spindle/error.hpp"
#include "spindle/io/submechanism_file.hpp"
#include "spindle/spatial/motion.hpp"

namespace spindle::detail {

/// Position of `name` in `list`, −1 if absent.
inline int indexOf(const std::vector<std::string>& list, const std::string& name) {
  const auto it = std::find(list.begin(), list.end(), name);
  return it == list.end() ? -1 : static_cast<int>(it - list.begin());
}

/// Every active and independent joint of a module must be one of its spanning-tree joints; a
/// ModelError naming the submechanism file, the module and the joint otherwise.
inline void requireJointsInSpanningTree(const ModuleSpec& spec, const std::string& source_file,
                                        const std::string& who) {
  for (const std::string& a : spec.active) {
    if (indexOf(spec.spanning_tree, a) < 0) {
      throw ModelError(source_file, who, "active joint '" + a + "' is not in its spanning tree");
    }
  }
  for (const std::string& y : spec.independent) {
    if (indexOf(spec.spanning_tree, y) < 0) {
      throw ModelError(source_file, who, "independent joint '" + y + "' is not in its spanning tree");
    }
  }
}

/// A number for messages, with 12 significant digits.
inline std::string str(double x) {
  std::ostringstream o;
  o.precision(12);
  o << x;
  return o.str();
}

/// "module '<label>'", the element named in a module's messages.
inline std::string moduleLabel(const ModuleSpec& spec) { return "module '" + spec.label() + "'"; }

inline Matrix3 rotation(const Vector3& axis, double angle) {
  // Rodrigues with the inline sin/cos: the closed-form modules evaluate several per closure, and
  // glibc's sincos is most of Eigen's AngleAxis there.
  double s = 0.0;
  double c = 1.0;
  sinCos(angle, s, c);
  const Vector3 sa = s * axis;
  const Vector3 ca = (1.0 - c) * axis;
  Matrix3 R;
  R << ca.x() * axis.x() + c, ca.x() * axis.y() - sa.z(), ca.x() * axis.z() + sa.y(),  //
      ca.x() * axis.y() + sa.z(), ca.y() * axis.y() + c, ca.y() * axis.z() - sa.x(),   //
      ca.x() * axis.z() - sa.y(), ca.y() * axis.z() + sa.x(), ca.z() * axis.z() + c;
  return R;
}

/// Signed angle that turns a onto b about the unit axis n (their components normal to n).
inline double angleAbout(const Vector3& n, const Vector3& a, const Vector3& b) {
  return std::atan2(n.dot(a.cross(b)), a.dot(b) - n.dot(a) * n.dot(b));
}

/// Unit twist of a revolute joint with axis w through the point p.
inline Motion revoluteTwist(const Vector3& w, const Vector3& p) { return {w, p.cross(w)}; }

/// Velocity and acceleration of the point p of a body with twist V and acceleration A (base frame).
inline Vector3 pointVelocity(const Motion& V, const Vector3& p) { return V.v + V.w.cross(p); }
inline Vector3 pointAcceleration(const Motion& A, const Motion& V, const Vector3& p) {
  return A.v + A.w.cross(p) + V.w.cross(pointVelocity(V, p));
}

// Paden–Kahan subproblem 2: angles with Rot(a1, b1) Rot(a2, b2) l = v for unit axes through the
// origin and ‖l‖ = ‖v‖. `branch` (±1) selects one of the two solutions. False if v is out of reach.
/// Paden–Kahan's reach test: below this fraction of ‖l‖² the solution is degenerate.
inline constexpr double kPointAlongTolerance = 1e-9;

inline bool pointAlong(const Vector3& a1, const Vector3& a2, const Vector3& l, const Vector3& v, double branch,
                       double& b1, double& b2) {
  const double c12 = a1.dot(a2);
  const Vector3 w = a1.cross(a2);
  const double ww = w.squaredNorm();  // = 1 − c12²
  // z = Rot(a2, b2) l = Rot(a1, −b1) v keeps l's component along a2 and v's along a1.
  const double u1 = a1.dot(v);
  const double u2 = a2.dot(l);
  const double alpha = (u1 - c12 * u2) / ww;
  const double beta = (u2 - c12 * u1) / ww;
  double gamma2 = (l.squaredNorm() - alpha * alpha - beta * beta - 2.0 * alpha * beta * c12) / ww;
  const double tiny = kPointAlongTolerance * l.squaredNorm();
  if (gamma2 < -tiny || !std::isfinite(gamma2)) return false;
  gamma2 = std::max(gamma2, 0.0);
  const Vector3 z = alpha * a1 + beta * a2 + branch * std::sqrt(gamma2) * w;
  b2 = angleAbout(a2, l, z);
  b1 = angleAbout(a1, z, v);
  return true;
}

}  // namespace spindle::detail
