#include "spindle/submechanisms/active_ankle_kinematics.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "torus_roots3.hpp"

namespace spindle::active_ankle {

namespace {

using Matrix63 = Eigen::Matrix<double, 6, 3>;

int legOf(int rod) { return rod / 2; }

// Rot(a, q) v by Rodrigues' formula.
Vector3 rotate(const Vector3& a, double q, const Vector3& v) {
  const double c = std::cos(q);
  const double s = std::sin(q);
  return c * v + s * a.cross(v) + (1.0 - c) * a.dot(v) * a;
}

double wrap(double q) { return std::atan2(std::sin(q), std::cos(q)); }

// Length scale of the mechanism, for relative tolerances.
double scaleOf(const ActiveAnkleGeometry& g) { return *std::max_element(g.rod_length.begin(), g.rod_length.end()); }

// The circle of rod i's crank point: centre, radius, and the crank point at q = 0 relative to the
// circle centre.
struct CrankCircle {
  Vector3 centre, zero;
  double radius = 0.0;
};

CrankCircle crankCircle(const ActiveAnkleGeometry& g, int rod) {
  const int k = legOf(rod);
  const Vector3& a = g.axis[k];
  const Vector3& c0 = g.crank_point[rod];
  CrankCircle c;
  c.centre = g.centre[k] + a.dot(c0) * a;
  c.zero = c0 - a.dot(c0) * a;
  c.radius = c.zero.norm();
  return c;
}

// The two angles at which rod i's crank point is at distance l_i from the EE point p (Alg. 5.1
// step 2, the circle replaced by two spheres: centres m ± (4/3) r n, radii (5/3) r).
const char* circleAngles(const ActiveAnkleGeometry& g, int rod, const Vector3& p, double& q_plus, double& q_minus) {
  const CrankCircle c = crankCircle(g, rod);
  const Vector3& n = g.axis[legOf(rod)];
  const std::array<Vector3, 3> m = {p, c.centre + (4.0 / 3.0) * c.radius * n, c.centre - (4.0 / 3.0) * c.radius * n};
  const Vector3 radius(g.rod_length[rod], (5.0 / 3.0) * c.radius, (5.0 / 3.0) * c.radius);
  Vector3 plus;
  Vector3 minus;
  if (const char* why = sphereIntersection(m, radius, plus, minus)) return why;
  const auto angle = [&](const Vector3& x) {
    const Vector3 v = x - c.centre;
    return std::atan2(n.dot(c.zero.cross(v)), c.zero.dot(v));
  };
  q_plus = angle(plus);
  q_minus = angle(minus);
  return nullptr;
}

}  // namespace

const char* sphereIntersection(const std::array<Vector3, 3>& m, const Vector3& radius, Vector3& plus, Vector3& minus) {
  using Matrix5 = Eigen::Matrix<double, 5, 5>;
  using Matrix4 = Eigen::Matrix4d;
  Matrix5 Q = Matrix5::Zero();
  for (int a = 1; a < 5; ++a) {
    Q(0, a) = 1.0;
    Q(a, 0) = 1.0;
  }
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) Q(1 + a, 1 + b) = (m[a] - m[b]).squaredNorm();
    Q(1 + a, 4) = radius[a] * radius[a];
    Q(4, 1 + a) = radius[a] * radius[a];
  }
  // MINOR(Q, rows, cols): determinant of the extracted submatrix (Alg. 5.2, 0-based indices).
  const auto minor = [&Q](const std::array<int, 4>& rows, const std::array<int, 4>& cols) {
    Matrix4 S;
    for (int a = 0; a < 4; ++a) {
      for (int b = 0; b < 4; ++b) S(a, b) = Q(rows[a], cols[b]);
    }
    return S.determinant();
  };
  const double d1234 = Q.partialPivLu().determinant() / 8.0;
  const double d123 = -minor({0, 1, 2, 3}, {0, 1, 2, 3}) / 4.0;
  const double d123_124 = -minor({0, 1, 2, 3}, {0, 1, 2, 4}) / 4.0;
  const double d123_134 = -minor({0, 1, 2, 3}, {0, 1, 3, 4}) / 4.0;
  const Vector3 v1 = m[1] - m[0];
  const Vector3 v2 = m[2] - m[0];
  const double scale = std::max(v1.squaredNorm(), v2.squaredNorm());
  if (!std::isfinite(d1234) || !(d123 > 1e-24 * scale * scale)) return "the sphere centres are collinear";
  // D(1234) scales as length⁶; a tangency within rounding counts as one point.
  if (d1234 < -1e-12 * scale * scale * scale) return "the spheres do not intersect";
  const Vector3 v0 = -d123_134 * v1 + d123_124 * v2;
  const Vector3 vd = std::sqrt(std::max(d1234, 0.0)) * v1.cross(v2);
  plus = m[0] + (v0 + vd) / d123;
  minus = m[0] + (v0 - vd) / d123;
  return nullptr;
}

Vector3 crankPoint(const ActiveAnkleGeometry& g, int rod, const Vector3& q) {
  const int k = legOf(rod);
  return g.centre[k] + rotate(g.axis[k], q[k], g.crank_point[rod]);
}

Vector3 eePoint(const ActiveAnkleGeometry& g, int rod, const AnklePose& pose) {
  return pose.e + pose.R * g.ee_point[rod];
}

Vector6 rodLengthErrors(const ActiveAnkleGeometry& g, const Vector3& q, const AnklePose& pose) {
  Vector6 err;
  for (int i = 0; i < 6; ++i) err[i] = (eePoint(g, i, pose) - crankPoint(g, i, q)).norm() - g.rod_length[i];
  return err;
}

double rigidityError(const ActiveAnkleGeometry& g, const Vector3& q, const AnklePose& pose) {
  return rodLengthErrors(g, q, pose).squaredNorm();
}

const char* inverseKinematics(const ActiveAnkleGeometry& g, const AnklePose& pose, Vector3& q) {
  if (!pose.R.allFinite() || !pose.e.allFinite()) return "the pose is not finite";
  for (int k = 0; k < 3; ++k) {
    std::array<double, 2> qi{};
    std::array<double, 2> qj{};
    if (const char* why = circleAngles(g, 2 * k, eePoint(g, 2 * k, pose), qi[0], qi[1])) return why;
    if (const char* why = circleAngles(g, 2 * k + 1, eePoint(g, 2 * k + 1, pose), qj[0], qj[1])) return why;
    // The most consistent pair: for the book's symmetric crank this is the book's most nearly
    // antipodal pair of points (cosine similarity of the two crank directions).
    double best = -2.0;
    for (double a : qi) {
      for (double b : qj) {
        const double similarity = std::cos(a - b);
        if (similarity > best) {
          best = similarity;
          q[k] = std::atan2(std::sin(a) + std::sin(b), std::cos(a) + std::cos(b));
        }
      }
    }
  }
  return nullptr;
}

const char* relaxedInverseKinematics(const ActiveAnkleGeometry& g, const AnklePose& pose, Vector3& q) {
  if (!pose.R.allFinite() || !pose.e.allFinite()) return "the pose is not finite";
  for (int k = 0; k < 3; ++k) {
    // ‖u − Rot(a, q) v‖² − l² for rod i (u = e_i − b, v = c_i(0) − b) is
    // |u|² + |v|² − l² − 2[cos q (u·v − (a·u)(a·v)) + sin q u·(a × v) + (a·u)(a·v)];
    // the difference of the leg's two rods is E cos q + F sin q + G (eq. 5.11).
    const Vector3& a = g.axis[k];
    double E = 0.0;
    double F = 0.0;
    double G = 0.0;
    for (int s = 0; s < 2; ++s) {
      const int i = 2 * k + s;
      const double sign = s == 0 ? 1.0 : -1.0;
      const Vector3 u = eePoint(g, i, pose) - g.centre[k];
      const Vector3& v = g.crank_point[i];
      const double au_av = a.dot(u) * a.dot(v);
      E += sign * -2.0 * (u.dot(v) - au_av);
      F += sign * -2.0 * u.dot(a.cross(v));
      G += sign * (u.squaredNorm() + v.squaredNorm() - g.rod_length[i] * g.rod_length[i] - 2.0 * au_av);
    }
    const double h2 = E * E + F * F - G * G;
    if (h2 < 0.0 || !std::isfinite(h2)) return "a leg cannot equalize its two rods (E² + F² < G²)";
    const double H = std::sqrt(h2);
    const double q_plus = wrap(2.0 * std::atan2(-F + H, G - E));
    const double q_minus = wrap(2.0 * std::atan2(-F - H, G - E));
    q[k] = std::abs(q_plus) <= std::abs(q_minus) ? q_plus : q_minus;
  }
  return nullptr;
}

const char* relaxedTranslativeForwardKinematics(const ActiveAnkleGeometry& g, const Vector3& q, const Matrix3& R,
                                                AnkleMode mode, Vector3& e) {
  std::array<Vector3, 3> centres;
  Vector3 radius;
  for (int k = 0; k < 3; ++k) {
    const int first = 2 * k;
    centres[k] = crankPoint(g, first, q) - R * g.ee_point[first];
    radius[k] = g.rod_length[first];
  }
  Vector3 plus;
  Vector3 minus;
  if (const char* why = sphereIntersection(centres, radius, plus, minus)) return why;
  const bool plus_nearer = (plus - g.reference_origin).norm() <= (minus - g.reference_origin).norm();
  e = plus_nearer == (mode == AnkleMode::Normal) ? plus : minus;
  return nullptr;
}

const char* rotativeInverseKinematics(const ActiveAnkleGeometry& g, const Matrix3& R, AnkleMode mode, double tolerance,
                                      int max_updates, RotativeIkResult& out) {
  AnklePose pose;
  pose.R = R;
  pose.e = g.reference_origin;
  out.updates = 0;
  for (;;) {
    if (const char* why = relaxedInverseKinematics(g, pose, out.q)) return why;
    out.e = pose.e;
    out.rigidity_error = rigidityError(g, out.q, pose);
    if (out.rigidity_error < tolerance) return nullptr;
    if (out.updates == max_updates) return "RIKM did not converge";
    if (const char* why = relaxedTranslativeForwardKinematics(g, out.q, R, mode, pose.e)) return why;
    ++out.updates;
  }
}

namespace {

// J_x, J_q of the rod constraints with the crank points c_i(q) given (they do not change while
// Newton's method moves the platform).
void jacobians(const ActiveAnkleGeometry& g, const std::array<Vector3, 6>& c, const AnklePose& pose, Matrix6& Jx,
               Matrix63& Jq) {
  Jq.setZero();
  for (int i = 0; i < 6; ++i) {
    const int k = legOf(i);
    const Vector3 Rp = pose.R * g.ee_point[i];
    const Vector3 w = pose.e + Rp - c[i];
    Jx.block<1, 3>(i, 0) = Rp.cross(w).transpose();
    Jx.block<1, 3>(i, 3) = w.transpose();
    Jq(i, k) = -w.dot(g.axis[k].cross(c[i] - g.centre[k]));
  }
}

}  // namespace

std::array<Vector3, 6> crankPoints(const ActiveAnkleGeometry& g, const Vector3& q) {
  std::array<Vector3, 6> c;
  for (int k = 0; k < 3; ++k) {
    const double cq = std::cos(q[k]);
    const double sq = std::sin(q[k]);
    const Vector3& a = g.axis[k];
    for (int i = 2 * k; i < 2 * k + 2; ++i) {
      const Vector3& v = g.crank_point[i];
      c[i] = g.centre[k] + cq * v + sq * a.cross(v) + (1.0 - cq) * a.dot(v) * a;
    }
  }
  return c;
}

void rodConstraintJacobians(const ActiveAnkleGeometry& g, const Vector3& q, const AnklePose& pose, Matrix6& Jx,
                            Matrix63& Jq) {
  jacobians(g, crankPoints(g, q), pose, Jx, Jq);
}

const char* forwardKinematics(const ActiveAnkleGeometry& g, const Vector3& q, AnklePose& pose, int max_iterations) {
  if (!q.allFinite() || !pose.R.allFinite() || !pose.e.allFinite()) return "the crank angles are not finite";
  const double scale = scaleOf(g);
  // Newton converges quadratically: once the rod errors are below 1e-9 of the rod length, one more
  // step leaves only rounding (a fixed threshold near rounding could stall). The step limit keeps a
  // poor warm start from jumping to another assembly mode.
  const double tolerance = 1e-9 * scale * scale;
  bool polished = false;
  const double s3 = scale * scale * scale;
  const double singular = 1e-12 * s3 * s3 * s3;  // det J_x scales as length⁹
  constexpr double kMaxRotationStep = 0.3;
  const std::array<Vector3, 6> c = crankPoints(g, q);
  Matrix6 Jx;
  Matrix63 Jq;
  Vector6 phi;
  AnklePose x = pose;
  for (int it = 0; it <= max_iterations; ++it) {
    for (int i = 0; i < 6; ++i) {
      phi[i] = 0.5 * ((x.e + x.R * g.ee_point[i] - c[i]).squaredNorm() - g.rod_length[i] * g.rod_length[i]);
    }
    if (!phi.allFinite()) return "the rod equations are not finite";
    const bool close = phi.cwiseAbs().maxCoeff() < tolerance;
    if (close && polished) {
      pose = x;
      return nullptr;
    }
    polished = close;
    if (it == max_iterations) break;
    jacobians(g, c, x, Jx, Jq);
    const Eigen::PartialPivLU<Matrix6> lu(Jx);
    if (!(std::abs(lu.determinant()) > singular)) {
      return "the rod constraint Jacobian is singular (the rods do not hold the platform)";
    }
    Vector6 step = -lu.solve(phi);
    const double turn = step.head<3>().norm();
    if (turn > kMaxRotationStep) step *= kMaxRotationStep / turn;
    if (step.tail<3>().norm() > scale) step *= scale / step.tail<3>().norm();
    const double angle = step.head<3>().norm();
    if (angle > 0.0) x.R = Eigen::AngleAxisd(angle, step.head<3>() / angle) * x.R;
    x.e += step.tail<3>();
  }
  return "Newton's method on the rod equations did not converge (no assembly)";
}

std::vector<AnklePose> forwardKinematicsAll(const ActiveAnkleGeometry& g, const Vector3& q, const AnklePose& reference,
                                            int grid) {
  if (!q.allFinite()) return {};
  const double scale = scaleOf(g);
  // From far seeds Newton needs more steps than from a warm start (0.3 rad per step at most).
  constexpr int kIterations = 80;
  constexpr double kSame = 1e-8;
  const auto from_seed = [&](const Vector3& angles, const auto& emit) {
    AnklePose seed;
    seed.R = (Eigen::AngleAxisd(angles[0], Vector3::UnitX()) * Eigen::AngleAxisd(angles[1], Vector3::UnitY()) *
              Eigen::AngleAxisd(angles[2], Vector3::UnitZ()))
                 .toRotationMatrix();
    for (const AnkleMode mode : {AnkleMode::Normal, AnkleMode::UpsideDown}) {
      if (relaxedTranslativeForwardKinematics(g, q, seed.R, mode, seed.e)) {
        if (mode == AnkleMode::UpsideDown) return;  // the same seed as the Normal one
        seed.e = g.reference_origin;
      }
      AnklePose x = seed;
      if (!forwardKinematics(g, q, x, kIterations)) emit(x);
    }
  };
  const auto same = [&](const AnklePose& a, const AnklePose& b) {
    return (a.R - b.R).cwiseAbs().maxCoeff() < kSame && (a.e - b.e).cwiseAbs().maxCoeff() < kSame * scale;
  };
  std::vector<AnklePose> found = detail::rootsOnTorus3<AnklePose>(from_seed, same, grid);
  const auto distance = [&](const AnklePose& p) {
    return (p.R - reference.R).norm() + (p.e - reference.e).norm() / scale;
  };
  std::sort(found.begin(), found.end(),
            [&](const AnklePose& a, const AnklePose& b) { return distance(a) < distance(b); });
  return found;
}

}  // namespace spindle::active_ankle

namespace spindle {

ActiveAnkleGeometry ActiveAnkleGeometry::book(double d, double r, double l) {
  ActiveAnkleGeometry g;
  const Vector3 i = Vector3::UnitX();
  const Vector3 j = Vector3::UnitY();
  const Vector3 k = Vector3::UnitZ();
  g.centre = {l * k, l * i, l * j};
  g.axis = {i, j, k};
  // c_12(0) = r ĵ, c_34(0) = r k̂, c_56(0) = r î; c_{i,j} = b ± c.
  g.crank_point = {r * j, -r * j, r * k, -r * k, r * i, -r * i};
  // e_1,2 = e ± d n̂, e_3,4 = e ± d â, e_5,6 = e ± d ŝ, with (ŝ, n̂, â) the platform's (x, y, z).
  g.ee_point = {d * j, -d * j, d * k, -d * k, d * i, -d * i};
  g.rod_length.fill(l);
  return g;
}

}  // namespace spindle
