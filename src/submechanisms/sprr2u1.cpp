#include "spindle/submechanisms/sprr2u1.hpp"

#include "damped_newton.hpp"
#include "module_geometry.hpp"
#include "plain_vectors.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "../spatial/sin_cos.hpp"
#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"

namespace spindle {

namespace {

using detail::angleAbout;
using detail::angleOf;
using detail::indexOf;
using detail::M3;
using detail::moduleLabel;
using detail::revoluteTwist;
using detail::str;
using detail::Twist;
using detail::V3;

using Vector2 = Eigen::Vector2d;
using Matrix2 = Eigen::Matrix2d;

constexpr int kJoints = 10;  // roll, pitch and four joints per leg
using VectorQ = Eigen::Matrix<double, kJoints, 1>;
using MatrixG = Eigen::Matrix<double, kJoints, 2>;

// The published URDFs leave the rod up to 1.3e-3 rad off perpendicular to the tangent of its
// circle at q = 0 (rounded angles); ten times that is no longer rounding but a rod that is not
// perpendicular to the revolute at its end, i.e. not a 2-SPRR leg.
constexpr double kOffsetTolerance = 1e-2;  // |cos ∠(rod, t)| at q = 0
// Joint axes that have to meet (the central U) may miss each other by this much [× length scale].
constexpr double kMeetTolerance = 1e-6;
// Below this [× length scale] a distance has collapsed: singular configuration or workspace edge.
constexpr double kCollapseTolerance = 1e-9;

struct LegRoles {
  int b1 = -1, b2 = -1, act = -1;  // tree bodies
};

}  // namespace

// The foot (pitch link) in the base frame and the unit twists of roll and pitch.
struct Sprr2u1Module::Pose {
  M3 R;
  V3 p;
  Twist xi_roll, xi_pitch;
};

// One leg for a foot pose (base frame): the rod end on its circle and the S joint pointing at it.
// Angles are carried as cosine and sine: the trigonometric functions run only for the joint angles
// that go into q (and for the Newton updates of β).
struct Sprr2u1Module::LegState {
  // The circle: centre, E axis n̂, and the directions to the projection of s (p̂) and n̂ × p̂ (q̂).
  V3 c, n, p_hat, q_hat;
  // The rod end at angle β from p̂ (cos β, sin β): radial m̂, tangent t, revolute axis τ, the rod
  // k − s; d_i and the stroke.
  double cos_beta = 1.0, sin_beta = 0.0;
  V3 m, t, tau, k, rod;
  double length = 0.0, stroke = 0.0;
  // The S joint: b_j = atan2(sin_b[j], cos_b[j]) (unnormalised: the arguments of angleAbout).
  std::array<double, 2> sin_b{0.0, 0.0};
  std::array<double, 2> cos_b{1.0, 1.0};
  // The rod: world axes w1, w2 (revolutes), w3 (rod), the inverse of the leg Jacobian
  // J = [w1 × (k − s), w2 × (k − s), w3] at the rod end, and J⁻¹ (r t) (the leg rates for a unit
  // E rate).
  V3 w1, w2, w3, x_E;
  M3 J_inv;
  // g = w3 × τ: a rotation ω of the rod changes w3·τ by ω·g (at fixed τ), a rotation ω of E by
  // −ω·g; h1, h2 = (w1, w2)·g.
  V3 g;
  double h1 = 0.0, h2 = 0.0;
  // Sensitivity of the rod-end condition w3·τ = 0 to the E angle (0 at the workspace edge), and
  // its inverse.
  double den = 0.0, inv_den = 0.0;

  /// The E rate ė and the leg rates x = (ḃ1, ḃ2, ḋ) for the foot twist V_F.
  void rates(const Twist& V_F, double& e_dot, V3& x) const {
    // k̇ = J ẋ_leg must equal the velocity of the E-link point k, which is v_F(k) + ė r t, and
    // the rod must stay perpendicular to τ: (ω_rod × w3)·τ + w3·(ω_E × τ) = 0. Both are linear
    // in ė.
    const V3 x_F = J_inv * pointVelocity(V_F, k);
    const double num = x_F.x * h1 + x_F.y * h2 - dot(V_F.w, g);
    e_dot = -num * inv_den;
    x = x_F + e_dot * x_E;
  }

  /// Moves the rod end by the small angle δ along its circle to first order, the leg with it
  /// (rates x_E): exact to O(δ²) and to δ times the change of x_E since it was computed.
  void advance(double delta, double r) {
    const V3 rt = r * t;
    const double c = 1.0 - 0.5 * delta * delta;
    const double cb = cos_beta * c - sin_beta * delta;
    sin_beta = sin_beta * c + cos_beta * delta;
    cos_beta = cb;
    const V3 m_old = m;
    m = m + delta * t;
    t = t - delta * m_old;
    tau = tau + delta * cross(n, tau);
    k = k + delta * rt;
    length += delta * dot(rod, rt) / length;
    rod = rod + delta * rt;
    stroke += delta * x_E.z;
    const double d1 = delta * x_E.x;
    const double d2 = delta * x_E.y;
    const double c1 = cos_b[0];
    const double c2 = cos_b[1];
    cos_b[0] -= d1 * sin_b[0];
    sin_b[0] += d1 * c1;
    cos_b[1] -= d2 * sin_b[1];
    sin_b[1] += d2 * c2;
    const V3 w_rod = x_E.x * w1 + x_E.y * w2;
    w3 = w3 + delta * cross(w_rod, w3);
    w2 = w2 + d1 * cross(w1, w2);
  }
};

// The Newton polish of one leg's rod-end condition (solveLegs).
struct Sprr2u1Module::Polish {
  bool active = false;
  bool fresh = true;     // J and den belong to the current β
  bool resolve = false;  // the S joint is to be solved at the new β
  double f_last = 0.0;
  double moved = 0.0;  // β − β at the last legJacobian
};

Sprr2u1Module::Pose Sprr2u1Module::footPose(const Vector2& y) const {
  Pose f;
  const double roll = y[y_roll_];
  const double pitch = y[y_pitch_];
  // The pitch joint frame X_roll.R Rot(a_roll, θ) X_pitch.R, its origin and the pitch axis are
  // linear in (cos θ, sin θ, 1 − cos θ): Rot(a, θ) = cos θ I + sin θ [a]× + (1 − cos θ) a aᵀ.
  double sn = 0.0;
  double c = 1.0;
  detail::sinCos(roll, sn, c);
  const double v = 1.0 - c;
  const auto mix = [&](const V3& k0, const V3& k1, const V3& k2) { return c * k0 + sn * k1 + v * k2; };
  const M3 K0(roll_frame_[0]);
  const M3 K1(roll_frame_[1]);
  const M3 K2(roll_frame_[2]);
  const M3 R_pitch_joint(mix(K0.r0, K1.r0, K2.r0), mix(K0.r1, K1.r1, K2.r1), mix(K0.r2, K1.r2, K2.r2));
  const V3 p_pitch = V3(X_roll_.p) + mix(V3(roll_origin_[0]), V3(roll_origin_[1]), V3(roll_origin_[2]));
  double sin_pitch = 0.0;
  double cos_pitch = 1.0;
  detail::sinCos(pitch, sin_pitch, cos_pitch);
  f.R = R_pitch_joint * rotation(V3(a_pitch_), cos_pitch, sin_pitch);
  f.p = p_pitch;
  f.xi_roll = {V3(xi_roll_.w), V3(xi_roll_.v)};
  f.xi_pitch = revoluteTwist(mix(V3(roll_axis_[0]), V3(roll_axis_[1]), V3(roll_axis_[2])), p_pitch);
  return f;
}

const char* Sprr2u1Module::placeRodEnd(const Leg& leg, double cos_beta, double sin_beta, LegState& l) const {
  const double tiny = kCollapseTolerance * length_scale_;
  l.cos_beta = cos_beta;
  l.sin_beta = sin_beta;
  l.m = cos_beta * l.p_hat + sin_beta * l.q_hat;
  l.t = cross(l.n, l.m);
  l.tau = leg.tau[0] * l.n + leg.tau[1] * l.m + leg.tau[2] * l.t;
  l.k = l.c + leg.r * l.m;
  l.rod = l.k - V3(leg.s);
  const double length2 = dot(l.rod, l.rod);
  l.length = std::sqrt(length2);
  // The stroke from ‖o + d a‖ = d_i.
  const double disc = leg.disc0 + length2;
  if (!(disc > tiny * tiny)) return "the rod is too short to reach the offset link";
  l.stroke = -leg.oa + leg.stroke_sign * std::sqrt(disc);
  return nullptr;
}

const char* Sprr2u1Module::pointRod(const Leg& leg, LegState& l) {
  // detail::pointAlong (Paden–Kahan subproblem 2) in the base frame: Rot(w1, b1) Rot(a2, b2)
  // rod_end = rod with a2 and rod_end the B_i2 axis and the rod end at b1 = b2 = 0 (the same
  // angles as in the joint frames). z = Rot(a2, b2) rod_end = Rot(w1, −b1) rod keeps the
  // components u2 of rod_end along a2 and u1 of the rod along w1, so the atan2 arguments of
  // b1 = angleAbout(w1, z, rod) and b2 = angleAbout(a2, rod_end, z) have the lengths ‖rod‖² − u1²
  // and ‖rod_end‖² − u2² (‖rod_end‖ = ‖rod‖ = d_i): their cosines and sines need no square root,
  // and the angles themselves are left to the caller (atan2 only for q).
  const V3 w1(leg.w1);
  const V3 a2(leg.a2_0);
  const V3 a_rod(leg.a_0);
  const V3& v = l.rod;
  const V3 rod_end = V3(leg.o_0) + l.stroke * a_rod;
  const double ll = dot(rod_end, rod_end);
  const double u1 = dot(w1, v);
  const double u2 = dot(a2, rod_end);
  const double alpha = (u1 - leg.c12 * u2) * leg.inv_ww12;
  const double beta = (u2 - leg.c12 * u1) * leg.inv_ww12;
  double gamma2 = (ll - alpha * alpha - beta * beta - 2.0 * alpha * beta * leg.c12) * leg.inv_ww12;
  if (gamma2 < -detail::kPointAlongTolerance * ll || !std::isfinite(gamma2)) {
    return "the S joint cannot point the rod at the offset link";
  }
  // 1/h1 and 1/h2 from one division.
  const double h1 = dot(v, v) - u1 * u1;
  const double h2 = ll - u2 * u2;
  const double inv_h12 = 1.0 / (h1 * h2);
  const double inv_h1 = h2 * inv_h12;
  const double inv_h2 = h1 * inv_h12;
  gamma2 = std::max(gamma2, 0.0);
  const V3 z = alpha * w1 + beta * a2 + (leg.u_branch * std::sqrt(gamma2)) * V3(leg.w12);
  // (a2·z = u2 and w1·z = u1: the last terms of angleAbout's cosine argument.)
  l.sin_b[1] = dot(a2, cross(rod_end, z));
  l.cos_b[1] = dot(rod_end, z) - u2 * u2;
  l.sin_b[0] = dot(w1, cross(z, v));
  l.cos_b[0] = dot(z, v) - u1 * u1;
  const double c1 = l.cos_b[0] * inv_h1;
  const double s1 = l.sin_b[0] * inv_h1;
  const double c2 = l.cos_b[1] * inv_h2;
  const double s2 = l.sin_b[1] * inv_h2;
  l.w1 = w1;
  l.w2 = rotate(w1, c1, s1, a2);
  // Rot(a2, b2) a_rod (Rodrigues with the constants a2 × a_rod, a2·a_rod), turned by Rot(w1, b1).
  const V3 a_rod2 = c2 * a_rod + s2 * V3(leg.a2_x_a_0) + ((1.0 - c2) * leg.a2_a_0) * a2;
  l.w3 = rotate(w1, c1, s1, a_rod2);
  return nullptr;
}

const char* Sprr2u1Module::legJacobian(const Leg& leg, LegState& l) {
  // J⁻¹ by its adjugate: the rows are the cross products of J's columns over det J; with
  // J = [w1 × ρ, w2 × ρ, w3] (ρ = k − s), σ = ρ·w3 and μ = (w1 × w2)·ρ these are
  // (w2 × ρ) × w3 = (w2·w3) ρ − σ w2, w3 × (w1 × ρ) = σ w1 − (w1·w3) ρ, (w1 × ρ) × (w2 × ρ) = μ ρ,
  // and det J = σ μ.
  const V3& rho = l.rod;
  const double sigma = dot(rho, l.w3);
  const double mu = dot(cross(l.w1, l.w2), rho);
  const double det = sigma * mu;
  if (!(std::abs(det) > kCollapseTolerance * dot(rho, rho))) {
    return "the rod is aligned with the first axis of its S joint (singular S joint)";
  }
  const double inv_det = 1.0 / det;
  const double inv_sigma = inv_det * mu;
  l.J_inv = {(inv_det * dot(l.w2, l.w3)) * rho - (inv_det * sigma) * l.w2,
             (inv_det * sigma) * l.w1 - (inv_det * dot(l.w1, l.w3)) * rho, inv_sigma * rho};
  l.x_E = l.J_inv * (leg.r * l.t);
  l.g = cross(l.w3, l.tau);
  l.h1 = dot(l.w1, l.g);
  l.h2 = dot(l.w2, l.g);
  l.den = l.x_E.x * l.h1 + l.x_E.y * l.h2 - dot(l.n, l.g);
  if (!(std::abs(l.den) > kCollapseTolerance)) {
    return "the rod is tangent to the offset link's circle (edge of the workspace)";
  }
  l.inv_den = 1.0 / l.den;
  return nullptr;
}

const char* Sprr2u1Module::placeCircle(const Leg& leg, const Pose& foot, LegState& l) const {
  const double tiny = kCollapseTolerance * length_scale_;
  l.c = foot.R * V3(leg.c) + foot.p;
  l.n = foot.R * V3(leg.n);
  // Book eqs. 4.1–4.3: δ = s − c split along n̂ (w) and in the circle's plane (ρ p̂).
  const V3 delta = V3(leg.s) - l.c;
  const double w = dot(l.n, delta);
  const V3 delta_p = delta - w * l.n;
  const double rho = std::sqrt(dot(delta_p, delta_p));
  if (!(rho > tiny)) return "the shank point lies on the axis of the foot-side revolute";
  const double inv_rho = 1.0 / rho;
  l.p_hat = inv_rho * delta_p;
  l.q_hat = cross(l.n, l.p_hat);
  // τ·(s − k) = 0 with k = c + r (cos β p̂ + sin β q̂): ρ (τ_m cos β − τ_t sin β) = τ_m r − τ_n w,
  // β = ±acos χ − φ with φ = atan2(τ_t, τ_m); cos β and sin β without the angles.
  const double chi = (leg.tau[1] * leg.r - leg.tau[0] * w) * (inv_rho * leg.inv_tau_plane);
  if (!(std::abs(chi) < 1.0)) return "the rod cannot stay perpendicular to the revolute at its end";
  const double sin_acos = leg.beta_branch * std::sqrt((1.0 - chi) * (1.0 + chi));
  return placeRodEnd(leg, chi * leg.tau_cos + sin_acos * leg.tau_sin, sin_acos * leg.tau_cos - chi * leg.tau_sin, l);
}

const char* Sprr2u1Module::solveLegs(const Pose& foot, std::array<LegState, 2>& l) const {
  if (const char* why = closedFormLegs(foot, l)) {
    return why;
  }
  // A rod axis that misses s: Newton on w3·τ = 0 from the closed form (its error is the tilt).
  // The steps divide by den of the closed form (a chord method), which changes with β by about
  // the relative size of the step, so J and den are only refreshed where the contraction is poor
  // (a large tilt), and at the solution for the rates. On the published URDFs f goes
  // 1.2e-4 → 4.8e-13 → 1e-17: one step solves the leg again, the second (4e-13 rad) moves it by
  // its rates.
  std::array<Polish, 2> polish;
  for (int i = 0; i < 2; ++i) {
    polish[i].active = !legs_[i].rod_through_s;
  }
  if (const char* why = polishLegs(l, polish)) {
    return why;
  }
  return finishPolish(l, polish);
}

const char* Sprr2u1Module::closedFormLegs(const Pose& foot, std::array<LegState, 2>& l) const {
  // The legs are independent; solved stage by stage, side by side, so that their (long, latency
  // bound) chains of square roots and divisions overlap.
  for (int i = 0; i < 2; ++i) {
    if (const char* why = placeCircle(legs_[i], foot, l[i])) {
      return why;
    }
  }
  for (int i = 0; i < 2; ++i) {
    if (const char* why = pointRod(legs_[i], l[i])) {
      return why;
    }
  }
  for (int i = 0; i < 2; ++i) {
    if (const char* why = legJacobian(legs_[i], l[i])) {
      return why;
    }
  }
  return nullptr;
}

const char* Sprr2u1Module::polishLegs(std::array<LegState, 2>& l, std::array<Polish, 2>& polish) const {
  for (int it = 0; it < 8 && (polish[0].active || polish[1].active); ++it) {
    for (int i = 0; i < 2; ++i) {
      if (!polish[i].active) {
        continue;
      }
      if (const char* why = polishStep(legs_[i], l[i], polish[i])) {
        return why;
      }
    }
    for (int i = 0; i < 2; ++i) {
      if (!polish[i].active || !polish[i].resolve) {
        continue;
      }
      if (const char* why = pointRod(legs_[i], l[i])) {
        return why;
      }
    }
  }
  return nullptr;
}

const char* Sprr2u1Module::finishPolish(std::array<LegState, 2>& l, const std::array<Polish, 2>& polish) const {
  for (int i = 0; i < 2; ++i) {
    if (polish[i].active && !(std::abs(dot(l[i].w3, l[i].tau)) <= 1e-13)) {
      return "the rod-end condition did not converge";
    }
  }
  for (int i = 0; i < 2; ++i) {
    if (polish[i].fresh) {
      continue;
    }
    if (const char* why = legJacobian(legs_[i], l[i])) {
      return why;
    }
  }
  return nullptr;
}

const char* Sprr2u1Module::polishStep(const Leg& leg, LegState& l, Polish& state) const {
  // f is the cosine between two unit vectors: 1e-14 is its rounding floor, where Newton's
  // quadratic convergence stops paying (1e-15 is never reached, costing all 8 iterations).
  const double f = dot(l.w3, l.tau);
  if (std::abs(f) <= 1e-14) {
    state.active = false;
    return nullptr;
  }
  if (!std::isfinite(f)) {
    // The S joint has collapsed since the last legJacobian, which tells how.
    if (const char* why = legJacobian(leg, l)) {
      return why;
    }
    return "the rod-end condition did not converge";
  }
  if (!state.fresh && std::abs(f) > 1e-2 * std::abs(state.f_last)) {
    if (const char* why = legJacobian(leg, l)) {
      return why;
    }
    state.moved = 0.0;
  }
  state.f_last = f;
  state.fresh = false;
  // β ← β − f / den, by the addition theorem; a step so small that the first order is exact
  // (the second order, and the change of x_E since legJacobian, below 1e-16) moves the leg
  // by its rates instead of solving it again.
  const double step = -f * l.inv_den;
  const bool tiny_step = std::abs(step) * (std::abs(state.moved) + std::abs(step)) < 1e-16;
  state.moved += step;
  state.resolve = !tiny_step;
  if (tiny_step) {
    l.advance(step, leg.r);
    return nullptr;
  }
  double cs = 0.0;
  double sn = 0.0;
  if (std::abs(step) < 1e-3) {
    // The polish's steps are of the order of the tilt: Taylor to below rounding (|step|⁵/120,
    // |step|⁶/720 < 1e-17).
    const double s2 = step * step;
    sn = step * (1.0 - s2 * (1.0 / 6.0));
    cs = 1.0 - s2 * (0.5 - s2 * (1.0 / 24.0));
  } else {
    cs = std::cos(step);
    sn = std::sin(step);
  }
  return placeRodEnd(leg, l.cos_beta * cs - l.sin_beta * sn, l.sin_beta * cs + l.cos_beta * sn, l);
}

const char* Sprr2u1Module::evaluateActuators(const Vector2& y, Vector2& u, Matrix2* A) const {
  if (!y.allFinite()) return "y is not finite";
  const Pose foot = footPose(y);
  std::array<LegState, 2> l;
  if (const char* why = solveLegs(foot, l)) return why;
  for (int i = 0; i < 2; ++i) {
    u[i] = l[i].stroke;
    if (!A) continue;
    for (int j = 0; j < 2; ++j) {
      double e_dot = 0.0;
      V3 x;
      l[i].rates(j == y_roll_ ? foot.xi_roll : foot.xi_pitch, e_dot, x);
      (*A)(i, j) = x.z;
    }
  }
  return nullptr;
}

void Sprr2u1Module::fail(const std::string& reason) const {
  throw NumericalError(source_.empty() ? spec().file_path : source_, moduleLabel(spec()), reason);
}

Vector2 Sprr2u1Module::actuated(const Vector2& y) const {
  Vector2 u;
  if (const char* why = evaluateActuators(y, u, nullptr)) {
    fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
  }
  return u;
}

Vector2 Sprr2u1Module::rodLengths(const Vector2& y) const {
  if (!y.allFinite()) fail("y is not finite");
  const Pose foot = footPose(y);
  std::array<LegState, 2> l;
  if (const char* why = solveLegs(foot, l)) {
    fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
  }
  return {l[0].length, l[1].length};
}

Matrix2 Sprr2u1Module::actuatorJacobian(const Vector2& y) const {
  Vector2 u;
  Matrix2 A;
  if (const char* why = evaluateActuators(y, u, &A)) {
    fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
  }
  return A;
}

double Sprr2u1Module::inverseConditionNumber(const Vector2& y) const {
  const Eigen::JacobiSVD<Matrix2> svd(actuatorJacobian(y));
  const Vector2& sv = svd.singularValues();
  return sv[1] / sv[0];
}

const char* Sprr2u1Module::solveForward(const Vector2& u, Vector2& y, int max_iterations) const {
  return detail::dampedNewton2(
      [this](const Vector2& yy, Vector2& uu, Matrix2* A) { return evaluateActuators(yy, uu, A); }, u, y, max_iterations,
      options_.tolerance, kCollapseTolerance);
}

// Reads the geometry from the URDF with a named ModelError for each way it can fail to be a
// 2-SPRR+1U: a long, linear sequence of checks, which split up would only scatter.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
Sprr2u1Module::Sprr2u1Module(const ModuleSpec& spec, const std::string& source_file, const Sprr2u1Options& options)
    : Submechanism(spec, kJoints, kJoints, 2, 2, 2,
                   [&] {
                     std::vector<int> idx;
                     for (const std::string& a : spec.active) idx.push_back(indexOf(spec.spanning_tree, a));
                     return idx;
                   }()),
      source_(source_file),
      options_(options) {
  const std::string who = moduleLabel(spec);
  const std::string& file = spec.file_path;
  const auto count = [](const std::vector<std::string>& v) { return std::to_string(v.size()); };
  if (file.empty()) throw ModelError(source_file, who, "a 2-SPRR+1U module needs a file_path to its URDF");
  if (spec.spanning_tree.size() != kJoints) {
    throw ModelError(source_file, who,
                     "a 2-SPRR+1U module has 10 spanning-tree joints (roll, pitch and per leg E, B1, B2, Act), not " +
                         count(spec.spanning_tree));
  }
  if (spec.independent.size() != 2) {
    throw ModelError(source_file, who,
                     "a 2-SPRR+1U module has two independent joints (roll, pitch), not " + count(spec.independent));
  }
  if (spec.active.size() != 2) {
    throw ModelError(source_file, who,
                     "a 2-SPRR+1U module has two active joints (the rods), not " + count(spec.active));
  }
  detail::requireJointsInSpanningTree(spec, source_file, who);

  // The file is the module URDF or a spanning tree that contains the module; the module's base is
  // the link that carries the roll joint, and only the module's joints are looked at.
  const Model model = loadUrdf(file);
  const auto bad = [&](const std::string& reason) { throw ModelError(file, who, reason + "; not a 2-SPRR+1U"); };
  const auto coord = [&](int body) { return indexOf(spec.spanning_tree, model.joint_name[body]); };
  const auto revolute = [&](int body) { return model.joint_type[body] == JointType::Revolute; };

  // The central U: the independent joint on the root carries the other.
  const int j0 = model.jointIndex(spec.independent[0]);
  const int j1 = model.jointIndex(spec.independent[1]);
  const int roll = coord(model.parent[j0]) < 0 ? j0 : j1;
  const int pitch = roll == j0 ? j1 : j0;
  const int base = model.parent[roll];
  const auto inModule = [&](int body) { return coord(body) >= 0; };
  if (coord(base) >= 0 || model.parent[pitch] != roll) {
    bad("the independent joints '" + spec.independent[0] + "' and '" + spec.independent[1] +
        "' must form a chain from the root link (roll, then pitch)");
  }
  if (!revolute(roll) || !revolute(pitch)) bad("roll and pitch must be revolute joints");
  y_roll_ = roll == j0 ? 0 : 1;
  y_pitch_ = 1 - y_roll_;
  i_roll_ = coord(roll);
  i_pitch_ = coord(pitch);
  X_roll_ = model.joint_placement[roll];
  X_pitch_ = model.joint_placement[pitch];
  a_roll_ = model.axis[roll];
  a_pitch_ = model.axis[pitch];
  xi_roll_ = revoluteTwist(X_roll_.R * a_roll_, X_roll_.p);
  {
    Matrix3 cross_a;
    cross_a << 0.0, -a_roll_.z(), a_roll_.y(), a_roll_.z(), 0.0, -a_roll_.x(), -a_roll_.y(), a_roll_.x(), 0.0;
    const Vector3 ra = X_roll_.R * a_roll_;
    roll_frame_ = {X_roll_.R * X_pitch_.R, X_roll_.R * cross_a * X_pitch_.R,
                   ra * (X_pitch_.R.transpose() * a_roll_).transpose()};
    roll_origin_ = {X_roll_.R * X_pitch_.p, X_roll_.R * a_roll_.cross(X_pitch_.p), a_roll_.dot(X_pitch_.p) * ra};
    for (int j = 0; j < 3; ++j) roll_axis_[j] = roll_frame_[j] * a_pitch_;
  }

  Data data(model);
  forwardKinematics(model, data, model.neutral());
  // Everything below is in the base link's frame.
  const SE3 base_inv = data.oMi[base].inverse();
  for (SE3& T : data.oMi) T = base_inv * T;
  const SE3& T_foot0 = data.oMi[pitch];

  // Foot side first (it tells a wrong choice of independent joints): two revolute leaves E_i.
  std::vector<int> e_joints;
  for (int b : model.children[pitch]) {
    if (!inModule(b)) continue;
    if (!revolute(b) || !model.children[b].empty()) {
      bad("'" + model.joint_name[b] + "' hangs from the foot (the link of pitch joint '" + model.joint_name[pitch] +
          "') but is not a revolute leaf E_i");
    }
    e_joints.push_back(b);
  }
  if (e_joints.size() != 2 || model.children[roll].size() != 1) {
    bad("the foot (the link of pitch joint '" + model.joint_name[pitch] + "') must carry exactly two revolutes E_i");
  }
  // Shank side: every other child of the root is the first revolute of an S joint.
  std::vector<LegRoles> chains;
  for (int b : model.children[base]) {
    if (b == roll || !inModule(b)) continue;
    LegRoles c;
    c.b1 = b;
    if (!revolute(b) || model.children[b].size() != 1) {
      bad("'" + model.joint_name[b] + "' must be a revolute with one child joint (B_i1)");
    }
    c.b2 = model.children[b][0];
    if (!revolute(c.b2) || model.children[c.b2].size() != 1) {
      bad("'" + model.joint_name[c.b2] + "' must be a revolute with one child joint (B_i2)");
    }
    c.act = model.children[c.b2][0];
    if (model.joint_type[c.act] != JointType::Prismatic || !model.children[c.act].empty()) {
      bad("'" + model.joint_name[c.act] + "' must be a prismatic rod ending the leg (Act_i)");
    }
    chains.push_back(c);
  }
  if (chains.size() != 2) bad("the root link must carry exactly two legs B_i1-B_i2-Act_i besides the roll joint");

  length_scale_ = 0.0;
  for (const LegRoles& c : chains) {
    length_scale_ = std::max(length_scale_, (data.oMi[c.act].p - data.oMi[c.b1].p).norm());
  }
  if (!(length_scale_ > 0.0)) bad("the rods have zero length at q = 0");

  // The U axes must meet (the foot turns about a point).
  {
    const Vector3 p1 = X_roll_.p;
    const Vector3 w1 = X_roll_.R * a_roll_;
    const Vector3 p2 = X_roll_.act(X_pitch_.p);
    const Vector3 w2 = X_roll_.R * X_pitch_.R * a_pitch_;
    const Vector3 w = w1.cross(w2);
    if (w.norm() < 1e-6) bad("the roll and pitch axes are parallel");
    const double miss = std::abs((p2 - p1).dot(w)) / w.norm();
    if (miss > kMeetTolerance * length_scale_) bad("the roll and pitch axes do not meet (" + str(miss) + " m apart)");
  }

  for (int i = 0; i < 2; ++i) {
    const int act = model.jointIndex(spec.active[i]);
    const auto chain = std::find_if(chains.begin(), chains.end(), [&](const LegRoles& c) { return c.act == act; });
    if (chain == chains.end()) bad("active joint '" + spec.active[i] + "' is not the rod of a leg");
    Leg& leg = legs_[i];
    const int b1 = chain->b1;
    const int b2 = chain->b2;
    leg.iB1 = coord(b1);
    leg.iB2 = coord(b2);
    leg.iAct = coord(act);

    // S joint: two revolutes with a common centre s.
    const SE3& X1 = model.joint_placement[b1];
    const SE3& X12 = model.joint_placement[b2];
    if (X12.p.norm() > kCollapseTolerance * length_scale_) {
      bad("'" + model.joint_name[b1] + "' and '" + model.joint_name[b2] +
          "' must share their origin (the S joint centre)");
    }
    leg.s = X1.p;
    leg.R1 = X1.R;
    leg.a1 = model.axis[b1];
    leg.R12 = X12.R;
    leg.a2 = model.axis[b2];
    if ((leg.a1.cross(leg.R12 * leg.a2)).norm() < 1e-6) {
      bad("'" + model.joint_name[b1] + "' and '" + model.joint_name[b2] + "' have parallel axes");
    }
    leg.o = model.joint_placement[act].p;
    leg.a = model.joint_placement[act].R * model.axis[act];
    const double oa = leg.o.dot(leg.a);
    if (std::abs(oa) < 0.5 * leg.o.norm()) bad("the rod '" + spec.active[i] + "' does not point away from its S joint");
    leg.stroke_sign = oa > 0.0 ? 1.0 : -1.0;
    leg.oa = oa;
    leg.disc0 = oa * oa - leg.o.squaredNorm();
    leg.w1 = leg.R1 * leg.a1;
    leg.a2_0 = leg.R1 * leg.R12 * leg.a2;
    leg.a_0 = leg.R1 * leg.R12 * leg.a;
    leg.o_0 = leg.R1 * leg.R12 * leg.o;
    leg.w12 = leg.w1.cross(leg.a2_0);
    leg.a2_x_a_0 = leg.a2_0.cross(leg.a_0);
    leg.a2_a_0 = leg.a2_0.dot(leg.a_0);
    leg.c12 = leg.w1.dot(leg.a2_0);
    leg.inv_ww12 = 1.0 / leg.w12.squaredNorm();

    // The rod end k at q = 0 and the foot-side revolute it belongs to: the nearer E joint.
    const Vector3 k0 = data.oMi[act].p;
    int e = e_joints[0];
    if ((data.oMi[e_joints[1]].p - k0).norm() < (data.oMi[e].p - k0).norm()) e = e_joints[1];
    leg.iE = coord(e);
    const SE3& XE = model.joint_placement[e];
    leg.n = (XE.R * model.axis[e]).normalized();
    const Vector3 k0_foot = T_foot0.inverse().act(k0);
    leg.c = XE.p + leg.n * leg.n.dot(k0_foot - XE.p);
    const Vector3 radial = k0_foot - leg.c;
    leg.r = radial.norm();
    if (leg.r < kCollapseTolerance * length_scale_) {
      bad("the end of rod '" + spec.active[i] + "' lies on the axis of '" + model.joint_name[e] +
          "' (no offset link: that is a 2-SPU+1U)");
    }
    leg.m0 = radial / leg.r;

    // The revolute at the rod end: its axis τ is perpendicular to the rod and, in the book, the
    // circle's tangent t; the URDFs' rounding leaves the rod up to 1.3e-3 rad off t, so τ is t made
    // perpendicular to the rod at q = 0. τ is fixed in the E link: constant in (n̂, m̂, t).
    const Vector3 n0 = T_foot0.R * leg.n;
    const Vector3 m0 = T_foot0.R * leg.m0;
    const Vector3 c0 = T_foot0.act(leg.c);
    const Vector3 t0 = n0.cross(m0);
    const Vector3 rod0 = data.oMi[b2].R * leg.a;
    const double tilt = std::abs(t0.dot(rod0));
    if (tilt > kOffsetTolerance) {
      bad("rod '" + spec.active[i] +
          "' is not perpendicular to the tangent of its offset link's circle at q = 0 (cosine " + str(tilt) + ")");
    }
    if ((leg.s - c0).dot(m0) <= 0.0) {
      bad("rod '" + spec.active[i] + "' is assembled on the far side of its circle (farthest-point branch)");
    }
    const Vector3 tau0 = (t0 - t0.dot(rod0) * rod0).normalized();
    leg.tau = Vector3(tau0.dot(n0), tau0.dot(m0), tau0.dot(t0));
    leg.tau_plane = std::hypot(leg.tau[1], leg.tau[2]);
    leg.inv_tau_plane = 1.0 / leg.tau_plane;
    leg.tau_phase = std::atan2(leg.tau[2], leg.tau[1]);
    leg.tau_cos = leg.tau[1] / leg.tau_plane;
    leg.tau_sin = leg.tau[2] / leg.tau_plane;
    leg.rod_through_s = leg.o.cross(leg.a).norm() <= kCollapseTolerance * leg.o.norm();
    // Of the two rod-end solutions of the closed form, the one nearer to q = 0's.
    {
      const Vector3 delta = leg.s - c0;
      const Vector3 delta_p = delta - n0 * n0.dot(delta);
      const double beta0 = angleAbout(n0, delta_p, m0);
      const double chi = (leg.tau[1] * leg.r - leg.tau[0] * n0.dot(delta)) / (delta_p.norm() * leg.tau_plane);
      const auto miss = [&](double sign) {
        return std::abs(std::remainder(sign * std::acos(chi) - leg.tau_phase - beta0, 2.0 * std::numbers::pi));
      };
      leg.beta_branch = miss(1.0) <= miss(-1.0) ? 1.0 : -1.0;
    }
    const Vector3 l0 = leg.R12 * leg.o;
    const Vector3 w = leg.a1.cross(leg.R12 * leg.a2);
    const double side = w.dot(l0) / (w.norm() * l0.norm());
    if (std::abs(side) < 1e-6) bad("the S joint of rod '" + spec.active[i] + "' is singular at q = 0");
    leg.u_branch = side > 0.0 ? 1.0 : -1.0;
  }
  if (legs_[0].iE == legs_[1].iE) {
    bad("both rods end at the foot-side revolute '" + spec.spanning_tree[legs_[0].iE] + "'");
  }

  // The reference configuration must close with q = 0 (up to the URDF's rounding).
  ModuleState s0 = Submechanism::createState();
  const Vector2 zero = Vector2::Zero();
  try {
    closeAt(zero, zero, s0);
  } catch (const NumericalError& e) {
    bad(std::string("y = 0 is outside the workspace: ") + e.reason());
  }
  if (s0.q.cwiseAbs().maxCoeff() > 1e-9) {
    bad("the URDF is not assembled at q = 0 (closure at y = 0 moves the passive joints by " +
        str(s0.q.cwiseAbs().maxCoeff()) + ")");
  }
}

ModuleState Sprr2u1Module::createState() const {
  ModuleState s = Submechanism::createState();
  const Vector2 zero = Vector2::Zero();
  closeAt(zero, zero, s);
  return s;
}

void Sprr2u1Module::closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const {
  if (y.size() != 2 || yd.size() != 2) fail("closure needs y and ẏ of size 2");
  const Vector2 y2 = y;
  const Vector2 yd2 = yd;
  closeAt(y2, yd2, s);
}

void Sprr2u1Module::closeAt(const Vector2& y, const Vector2& yd, ModuleState& s) const {
  if (!y.allFinite() || !yd.allFinite()) fail("y or ẏ is not finite");
  const Pose foot = footPose(y);
  const Twist V_F = yd[y_roll_] * foot.xi_roll + yd[y_pitch_] * foot.xi_pitch;
  // The foot's acceleration at ÿ = 0: the pitch screw turns with the roll link.
  const Twist A_F = (yd[y_roll_] * yd[y_pitch_]) * cross(foot.xi_roll, foot.xi_pitch);

  // Everything goes into locals first, so that s stays untouched if y is outside the workspace.
  VectorQ q = VectorQ::Zero();
  VectorQ g = VectorQ::Zero();
  MatrixG G = MatrixG::Zero();
  q[i_roll_] = y[y_roll_];
  q[i_pitch_] = y[y_pitch_];
  G(i_roll_, y_roll_) = 1.0;
  G(i_pitch_, y_pitch_) = 1.0;

  std::array<LegState, 2> legs;
  if (const char* why = solveLegs(foot, legs)) {
    fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
  }
  // Positions first: E turns m₀ onto m̂ on the foot (detail::angleAbout), the S angles from their
  // atan2 arguments. Their divisions run while the long dependent chain of G and g below waits
  // on its own (after it, the out-of-order window could not reach them).
  for (int i = 0; i < 2; ++i) {
    const Leg& leg = legs_[i];
    const LegState& l = legs[i];
    const V3 n(leg.n);
    const V3 m0(leg.m0);
    const V3 m = transposeTimes(foot.R, l.m);
    q[leg.iE] = angleOf(dot(n, cross(m0, m)), dot(m0, m) - dot(n, m0) * dot(n, m));
    q[leg.iB1] = angleOf(l.sin_b[0], l.cos_b[0]);
    q[leg.iB2] = angleOf(l.sin_b[1], l.cos_b[1]);
    q[leg.iAct] = l.stroke;
  }
  // Leg by leg, side by side as in solveLegs.
  for (int i = 0; i < 2; ++i) {
    const Leg& leg = legs_[i];
    const LegState& l = legs[i];
    // G, column by column.
    std::array<double, 2> e_dot{};
    std::array<V3, 2> x;
    for (int j = 0; j < 2; ++j) {
      l.rates(j == y_roll_ ? foot.xi_roll : foot.xi_pitch, e_dot[j], x[j]);
      G(leg.iE, j) = e_dot[j];
      G(leg.iB1, j) = x[j].x;
      G(leg.iB2, j) = x[j].y;
      G(leg.iAct, j) = x[j].z;
    }
    // g = q̈ at ÿ = 0, from the velocity relations differentiated once more: first with ë = 0,
    // then ë from the rod-end condition (the same sensitivity as for the rates). The rates for
    // V_F = Σ ẏ_j ξ_j are G ẏ (rates() is linear in the twist).
    const double e_rate = yd[0] * e_dot[0] + yd[1] * e_dot[1];
    const V3 rate = yd[0] * x[0] + yd[1] * x[1];
    // The rod end k on E, which turns at ė about n̂ (fixed in the foot) relative to the foot: at
    // ë = 0 it moves with the foot's point at k plus r ė t, with the Coriolis and centripetal
    // terms 2 ė ω_F × (r t) − ė² r m̂, and E's angular acceleration is α_F + ė ω_F × n̂.
    const V3 rt = leg.r * l.t;
    const V3 v_Fk = pointVelocity(V_F, l.k);
    const V3 v_k = v_Fk + e_rate * rt;
    const V3 a_k0 = A_F.v + cross(A_F.w, l.k) + cross(V_F.w, v_Fk) + (2.0 * e_rate) * cross(V_F.w, rt) -
                    (e_rate * e_rate * leg.r) * l.m;
    const V3 w_E = V_F.w + e_rate * l.n;
    const V3 alpha_E0 = A_F.w + e_rate * cross(V_F.w, l.n);
    // The leg: k̈ = J q̈ + (J̇ q̇). The chain B_i1, B_i2, Act_i about s: the rod turns with
    // ω = ḃ1 w1 + ḃ2 w2 and slides at ḋ along w3, so J̇ q̇ = ḃ1 ḃ2 (w1 × w2) × (k − s) +
    // 2 ḋ ω × w3 + ω × (ω × (k − s)) = ḃ1 ḃ2 (w1 × w2) × (k − s) + ḋ ω × w3 + ω × k̇.
    const V3 w_rod = rate.x * l.w1 + rate.y * l.w2;
    const V3 dw_bias = (rate.x * rate.y) * cross(l.w1, l.w2);
    const V3 w3_dot = cross(w_rod, l.w3);
    const V3 acc0 = l.J_inv * (a_k0 - rate.z * w3_dot - cross(dw_bias, l.rod) - cross(w_rod, v_k));
    // The rod-end condition w3·τ = 0 twice differentiated (w3 turns with the rod, τ with E).
    const V3 dw_rod0 = acc0.x * l.w1 + acc0.y * l.w2 + dw_bias;
    const V3 tau_dot = cross(w_E, l.tau);
    const double h_dd0 = dot(dw_rod0 - alpha_E0, l.g) + dot(cross(w_rod, w3_dot), l.tau) + 2.0 * dot(w3_dot, tau_dot) +
                         dot(l.w3, cross(w_E, tau_dot));
    const double e_ddot = -h_dd0 * l.inv_den;
    const V3 acc = acc0 + e_ddot * l.x_E;
    g[leg.iE] = e_ddot;
    g[leg.iB1] = acc.x;
    g[leg.iB2] = acc.y;
    g[leg.iAct] = acc.z;
  }
  s.y = y;
  s.q = q;
  s.G = G;
  s.g = g;
  updateActuatorJacobian(s);
}

void Sprr2u1Module::independentFromActuated(ConstVectorRef u, ModuleState& s) const {
  if (u.size() != 2) fail("independentFromActuated needs u of size 2");
  const Vector2 u2 = u;
  if (!u2.allFinite()) fail("actuator values u are not finite");
  Vector2 y = s.y.size() == 2 && s.y.allFinite() ? Vector2(s.y) : Vector2::Zero();
  if (const char* why = solveForward(u2, y, options_.max_iterations)) {
    fail("actuator values u = (" + str(u2[0]) + ", " + str(u2[1]) + ") m: " + why);
  }
  const Vector2 zero = Vector2::Zero();
  closeAt(y, zero, s);
}

std::vector<Vector2> Sprr2u1Module::forwardSolutions(const Vector2& u) const {
  // Coarse seeds need more steps than the warm-started forward map.
  return detail::rootsOnTorus([&](Vector2& y) { return solveForward(u, y, 60); }, options_.seed_grid);
}

std::vector<VectorX> Sprr2u1Module::assemblyModes(ConstVectorRef u) const {
  if (u.size() != 2 || !u.allFinite()) fail("assemblyModes needs 2 finite actuator values");
  std::vector<VectorX> out;
  for (const Vector2& y : forwardSolutions(u)) out.emplace_back(y);
  return out;
}

SubmechanismPtr createSprr2u1Module(const ModuleSpec& spec, const std::string& source_file) {
  return std::make_shared<Sprr2u1Module>(spec, source_file);
}

}  // namespace spindle
