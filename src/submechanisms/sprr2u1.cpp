#include "spindle/submechanisms/sprr2u1.hpp"

#include "damped_newton.hpp"
#include "module_geometry.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"

namespace spindle {

namespace {

using detail::angleAbout;
using detail::indexOf;
using detail::moduleLabel;
using detail::pointAcceleration;
using detail::pointAlong;
using detail::pointVelocity;
using detail::revoluteTwist;
using detail::rotation;
using detail::str;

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
  Matrix3 R;
  Vector3 p;
  Motion xi_roll, xi_pitch;
};

// One leg for a foot pose (base frame): the rod end on its circle and the S joint pointing at it.
struct Sprr2u1Module::LegState {
  // The circle: centre, E axis n̂, and the directions to the projection of s (p̂) and n̂ × p̂ (q̂).
  Vector3 c, n, p_hat, q_hat;
  // The rod end at angle β from p̂: radial m̂, tangent t, revolute axis τ; d_i and the stroke.
  double beta = 0.0;
  Vector3 m, t, tau, k;
  double length = 0.0, stroke = 0.0;
  // The S joint and the rod: angles, world axes w1, w2 (revolutes), w3 (rod), the leg Jacobian
  // J = [w1 × (k − s), w2 × (k − s), w3] at the rod end, and J⁻¹ (r t) (the leg rates for a unit
  // E rate).
  double b1 = 0.0, b2 = 0.0;
  Vector3 w1, w2, w3, x_E;
  Eigen::PartialPivLU<Matrix3> lu;
  // Sensitivity of the rod-end condition w3·τ = 0 to the E angle (0 at the workspace edge).
  double den = 0.0;
};

Sprr2u1Module::Pose Sprr2u1Module::footPose(const Vector2& y) const {
  Pose f;
  const Matrix3 R_roll = X_roll_.R * rotation(a_roll_, y[y_roll_]);
  const Matrix3 R_pitch_joint = R_roll * X_pitch_.R;
  const Vector3 p_pitch = X_roll_.p + R_roll * X_pitch_.p;
  f.R = R_pitch_joint * rotation(a_pitch_, y[y_pitch_]);
  f.p = p_pitch;
  f.xi_roll = revoluteTwist(X_roll_.R * a_roll_, X_roll_.p);
  f.xi_pitch = revoluteTwist(R_pitch_joint * a_pitch_, p_pitch);
  return f;
}

const char* Sprr2u1Module::placeRodEnd(const Leg& leg, double beta, LegState& l) const {
  const double tiny = kCollapseTolerance * length_scale_;
  l.beta = beta;
  l.m = std::cos(beta) * l.p_hat + std::sin(beta) * l.q_hat;
  l.t = l.n.cross(l.m);
  l.tau = leg.tau[0] * l.n + leg.tau[1] * l.m + leg.tau[2] * l.t;
  l.k = l.c + leg.r * l.m;
  l.length = (l.k - leg.s).norm();
  // The stroke from ‖o + d a‖ = d_i.
  const double oa = leg.o.dot(leg.a);
  const double disc = oa * oa - leg.o.squaredNorm() + l.length * l.length;
  if (!(disc > tiny * tiny)) return "the rod is too short to reach the offset link";
  l.stroke = -oa + leg.stroke_sign * std::sqrt(disc);
  return nullptr;
}

const char* Sprr2u1Module::pointRod(const Leg& leg, LegState& l) {
  const Vector3 rod = l.k - leg.s;
  const Vector3 a2 = leg.R12 * leg.a2;  // B_i2 axis in the B_i1 link
  const Vector3 rod_end = leg.R12 * (leg.o + l.stroke * leg.a);
  if (!pointAlong(leg.a1, a2, rod_end, leg.R1.transpose() * rod, leg.u_branch, l.b1, l.b2)) {
    return "the S joint cannot point the rod at the offset link";
  }
  const Matrix3 R_b1 = leg.R1 * rotation(leg.a1, l.b1);
  l.w1 = leg.R1 * leg.a1;
  l.w2 = R_b1 * a2;
  l.w3 = R_b1 * rotation(a2, l.b2) * leg.R12 * leg.a;
  Matrix3 J;
  J << l.w1.cross(rod), l.w2.cross(rod), l.w3;
  l.lu.compute(J);
  if (!(std::abs(l.lu.determinant()) > kCollapseTolerance * rod.squaredNorm())) {
    return "the rod is aligned with the first axis of its S joint (singular S joint)";
  }
  l.x_E = l.lu.solve(leg.r * l.t);
  const Vector3 g = l.w3.cross(l.tau);
  l.den = l.x_E[0] * l.w1.dot(g) + l.x_E[1] * l.w2.dot(g) + l.w3.dot(l.n.cross(l.tau));
  if (!(std::abs(l.den) > kCollapseTolerance)) {
    return "the rod is tangent to the offset link's circle (edge of the workspace)";
  }
  return nullptr;
}

const char* Sprr2u1Module::solveLeg(const Leg& leg, const Pose& foot, LegState& l) const {
  const double tiny = kCollapseTolerance * length_scale_;
  l.c = foot.R * leg.c + foot.p;
  l.n = foot.R * leg.n;
  // Book eqs. 4.1–4.3: δ = s − c split along n̂ (w) and in the circle's plane (ρ p̂).
  const Vector3 delta = leg.s - l.c;
  const double w = l.n.dot(delta);
  const Vector3 delta_p = delta - w * l.n;
  const double rho = delta_p.norm();
  if (!(rho > tiny)) return "the shank point lies on the axis of the foot-side revolute";
  l.p_hat = delta_p / rho;
  l.q_hat = l.n.cross(l.p_hat);
  // τ·(s − k) = 0 with k = c + r (cos β p̂ + sin β q̂): ρ (τ_m cos β − τ_t sin β) = τ_m r − τ_n w.
  const double chi = (leg.tau[1] * leg.r - leg.tau[0] * w) / (rho * leg.tau_plane);
  if (!(std::abs(chi) < 1.0)) return "the rod cannot stay perpendicular to the revolute at its end";
  if (const char* why = placeRodEnd(leg, leg.beta_branch * std::acos(chi) - leg.tau_phase, l)) return why;
  if (const char* why = pointRod(leg, l)) return why;
  if (leg.rod_through_s) return nullptr;
  // The rod axis misses s: Newton on w3·τ = 0 from the closed form (its error is the tilt).
  for (int it = 0; it < 8; ++it) {
    // f is the cosine between two unit vectors: 1e-14 is its rounding floor, where Newton's
    // quadratic convergence stops paying (1e-15 is never reached, costing all 8 iterations).
    const double f = l.w3.dot(l.tau);
    if (std::abs(f) <= 1e-14) return nullptr;
    if (const char* why = placeRodEnd(leg, l.beta - f / l.den, l)) return why;
    if (const char* why = pointRod(leg, l)) return why;
  }
  return std::abs(l.w3.dot(l.tau)) <= 1e-13 ? nullptr : "the rod-end condition did not converge";
}

void Sprr2u1Module::legRates(const LegState& l, const Motion& V_F, double& e_dot, Vector3& x) {
  // k̇ = J ẋ_leg must equal the velocity of the E-link point k, which is v_F(k) + ė r t, and the
  // rod must stay perpendicular to τ: (ω_rod × w3)·τ + w3·(ω_E × τ) = 0. Both are linear in ė.
  const Vector3 x_F = l.lu.solve(pointVelocity(V_F, l.k));
  const Vector3 g = l.w3.cross(l.tau);
  const double num = x_F[0] * l.w1.dot(g) + x_F[1] * l.w2.dot(g) + l.w3.dot(V_F.w.cross(l.tau));
  e_dot = -num / l.den;
  x = x_F + e_dot * l.x_E;
}

const char* Sprr2u1Module::evaluateActuators(const Vector2& y, Vector2& u, Matrix2* A) const {
  if (!y.allFinite()) return "y is not finite";
  const Pose foot = footPose(y);
  for (int i = 0; i < 2; ++i) {
    LegState l;
    if (const char* why = solveLeg(legs_[i], foot, l)) return why;
    u[i] = l.stroke;
    if (!A) continue;
    for (int j = 0; j < 2; ++j) {
      double e_dot = 0.0;
      Vector3 x;
      legRates(l, j == y_roll_ ? foot.xi_roll : foot.xi_pitch, e_dot, x);
      (*A)(i, j) = x[2];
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
  Vector2 d;
  for (int i = 0; i < 2; ++i) {
    LegState l;
    if (const char* why = solveLeg(legs_[i], foot, l)) {
      fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
    }
    d[i] = l.length;
  }
  return d;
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
  for (const LegRoles& c : chains)
    length_scale_ = std::max(length_scale_, (data.oMi[c.act].p - data.oMi[c.b1].p).norm());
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
    leg.tau_phase = std::atan2(leg.tau[2], leg.tau[1]);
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
  const Motion V_F = yd[y_roll_] * foot.xi_roll + yd[y_pitch_] * foot.xi_pitch;
  // The foot's acceleration at ÿ = 0: the pitch screw turns with the roll link.
  const Motion A_F = (yd[y_roll_] * yd[y_pitch_]) * foot.xi_roll.cross(foot.xi_pitch);

  // Everything goes into locals first, so that s stays untouched if y is outside the workspace.
  VectorQ q = VectorQ::Zero();
  VectorQ g = VectorQ::Zero();
  MatrixG G = MatrixG::Zero();
  q[i_roll_] = y[y_roll_];
  q[i_pitch_] = y[y_pitch_];
  G(i_roll_, y_roll_) = 1.0;
  G(i_pitch_, y_pitch_) = 1.0;

  for (const Leg& leg : legs_) {
    LegState l;
    if (const char* why = solveLeg(leg, foot, l)) {
      fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
    }
    // Positions: E turns m₀ onto m̂ on the foot.
    q[leg.iE] = angleAbout(leg.n, leg.m0, foot.R.transpose() * l.m);
    q[leg.iB1] = l.b1;
    q[leg.iB2] = l.b2;
    q[leg.iAct] = l.stroke;

    // G, column by column.
    for (int j = 0; j < 2; ++j) {
      double e_dot = 0.0;
      Vector3 x;
      legRates(l, j == y_roll_ ? foot.xi_roll : foot.xi_pitch, e_dot, x);
      G(leg.iE, j) = e_dot;
      G(leg.iB1, j) = x[0];
      G(leg.iB2, j) = x[1];
      G(leg.iAct, j) = x[2];
    }

    // g = q̈ at ÿ = 0, from the velocity relations differentiated once more: first with ë = 0,
    // then ë from the rod-end condition (the same sensitivity as for the rates).
    double e_dot = 0.0;
    Vector3 x;
    legRates(l, V_F, e_dot, x);
    const Motion xi_E = revoluteTwist(l.n, l.c);
    const Motion V_E = V_F + e_dot * xi_E;
    const Motion A_E0 = A_F + e_dot * V_F.cross(xi_E);  // the E screw turns with the foot
    const Vector3 v_k = pointVelocity(V_E, l.k);
    const Vector3 a_k0 = pointAcceleration(A_E0, V_E, l.k);
    // The leg: k̈ = J q̈ + (J̇ q̇), J̇ q̇ from the twists of the chain B_i1, B_i2, Act_i.
    const Motion xi1 = revoluteTwist(l.w1, leg.s);
    const Motion xi2 = revoluteTwist(l.w2, leg.s);
    const Motion xi3(Vector3::Zero(), l.w3);
    const Motion V1 = x[0] * xi1;
    const Motion V2 = V1 + x[1] * xi2;
    const Motion V_A = V2 + x[2] * xi3;
    const Motion bias = x[1] * V1.cross(xi2) + x[2] * V2.cross(xi3);
    const Vector3 acc0 = l.lu.solve(a_k0 - pointVelocity(bias, l.k) - V_A.w.cross(v_k));
    // The rod-end condition w3·τ = 0 twice differentiated (w3 turns with the rod, τ with E).
    const Vector3 w_rod = V_A.w;
    const Vector3 w_E = V_E.w;
    const Vector3 dw_rod0 = acc0[0] * l.w1 + acc0[1] * l.w2 + bias.w;
    const Vector3 w3_dot = w_rod.cross(l.w3);
    const Vector3 tau_dot = w_E.cross(l.tau);
    const double h_dd0 = (dw_rod0.cross(l.w3) + w_rod.cross(w3_dot)).dot(l.tau) + 2.0 * w3_dot.dot(tau_dot) +
                         l.w3.dot(A_E0.w.cross(l.tau) + w_E.cross(tau_dot));
    const double e_ddot = -h_dd0 / l.den;
    const Vector3 acc = acc0 + e_ddot * l.x_E;
    g[leg.iE] = e_ddot;
    g[leg.iB1] = acc[0];
    g[leg.iB2] = acc[1];
    g[leg.iAct] = acc[2];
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
  std::vector<Vector2> found;
  const int n = std::max(options_.seed_grid, 2);
  const double pi = std::numbers::pi;
  const double step = 2.0 * pi / n;
  const auto wrap = [&](double a) { return std::remainder(a, 2.0 * pi); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      Vector2 y(-pi + (i + 0.5) * step, -pi + (j + 0.5) * step);
      // Coarse seeds need more steps than the warm-started forward map.
      if (solveForward(u, y, 60)) continue;
      y = Vector2(wrap(y[0]), wrap(y[1]));
      const bool known = std::any_of(found.begin(), found.end(), [&](const Vector2& f) {
        return std::max(std::abs(wrap(f[0] - y[0])), std::abs(wrap(f[1] - y[1]))) < 1e-8;
      });
      if (!known) found.push_back(y);
    }
  }
  std::sort(found.begin(), found.end(), [](const Vector2& a, const Vector2& b) { return a.norm() < b.norm(); });
  return found;
}

SubmechanismPtr createSprr2u1Module(const ModuleSpec& spec, const std::string& source_file) {
  return std::make_shared<Sprr2u1Module>(spec, source_file);
}

}  // namespace spindle
