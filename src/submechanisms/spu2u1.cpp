#include "spindle/submechanisms/spu2u1.hpp"

#include "damped_newton.hpp"
#include "module_geometry.hpp"
#include "plain_vectors.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "../spatial/sin_cos.hpp"
#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"
#include "spindle/submechanisms/numerical.hpp"

namespace spindle {

namespace {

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

constexpr int kJoints = 8;  // the two U joints and three joints per leg
using VectorQ = Eigen::Matrix<double, kJoints, 1>;
using MatrixG = Eigen::Matrix<double, kJoints, 2>;

// Below this [× length scale] a distance has collapsed: singular configuration or workspace edge.
constexpr double kCollapseTolerance = 1e-9;

struct LegRoles {
  int b1 = -1, b2 = -1, act = -1;
};

}  // namespace

// The platform (link of U₂) in the base frame and the unit twists of U₁ and U₂.
struct Spu2u1Module::Pose {
  M3 R;
  V3 p;
  Twist xi1, xi2;
};

// One leg for a platform pose (base frame), in the plain vectors of the 2-SPRR+1U's closure (see
// plain_vectors.hpp); the S angles are carried as their atan2 arguments.
struct Spu2u1Module::LegState {
  V3 k;    // rod end = platform point f
  V3 rod;  // k − s
  double length = 0.0, stroke = 0.0;
  // b_j = atan2(sin_b[j], cos_b[j]) (unnormalised).
  std::array<double, 2> sin_b{0.0, 0.0};
  std::array<double, 2> cos_b{1.0, 1.0};
  V3 w1, w2, w3;  // S axes and rod axis
  M3 J_inv;       // of J = [w1 × (k − s), w2 × (k − s), w3]
};

Spu2u1Module::Pose Spu2u1Module::platformPose(const Vector2& y) const {
  Pose P;
  // The U₂ joint frame X_u1.R Rot(a_u1, θ) X_u2.R, its origin and the U₂ axis are linear in
  // (cos θ, sin θ, 1 − cos θ): Rot(a, θ) = cos θ I + sin θ [a]× + (1 − cos θ) a aᵀ.
  double sn = 0.0;
  double c = 1.0;
  detail::sinCos(y[y_u1_], sn, c);
  const double v = 1.0 - c;
  const auto mix = [&](const V3& k0, const V3& k1, const V3& k2) { return c * k0 + sn * k1 + v * k2; };
  const M3 K0(u1_frame_[0]);
  const M3 K1(u1_frame_[1]);
  const M3 K2(u1_frame_[2]);
  const M3 R2j(mix(K0.r0, K1.r0, K2.r0), mix(K0.r1, K1.r1, K2.r1), mix(K0.r2, K1.r2, K2.r2));
  const V3 p2 = V3(X_u1_.p) + mix(V3(u1_origin_[0]), V3(u1_origin_[1]), V3(u1_origin_[2]));
  double s2 = 0.0;
  double c2 = 1.0;
  detail::sinCos(y[y_u2_], s2, c2);
  P.R = R2j * rotation(V3(a_u2_), c2, s2);
  P.p = p2;
  P.xi1 = {V3(xi_u1_.w), V3(xi_u1_.v)};
  P.xi2 = revoluteTwist(mix(V3(u1_axis_[0]), V3(u1_axis_[1]), V3(u1_axis_[2])), p2);
  return P;
}

const char* Spu2u1Module::solveLeg(const Leg& leg, const Pose& P, LegState& l) const {
  const double tiny = kCollapseTolerance * length_scale_;
  l.k = P.R * V3(leg.f) + P.p;
  l.rod = l.k - V3(leg.s);
  const double length2 = dot(l.rod, l.rod);
  l.length = std::sqrt(length2);
  // The stroke from ‖o + d a‖ = d_i.
  const double disc = leg.disc0 + length2;
  if (!(disc > tiny * tiny)) return "the rod cannot reach the platform point (below its minimum length)";
  l.stroke = -leg.oa + leg.stroke_sign * std::sqrt(disc);
  return pointRod(leg, l);
}

const char* Spu2u1Module::pointRod(const Leg& leg, LegState& l) {
  // detail::pointAlong (Paden–Kahan subproblem 2) in the base frame, as in the 2-SPRR+1U:
  // Rot(w1, b1) Rot(a2, b2) rod_end = rod with a2 and rod_end the B_i2 axis and the rod end at
  // b1 = b2 = 0. The atan2 arguments of b1 and b2 have the lengths ‖rod‖² − u1² and
  // ‖rod_end‖² − u2², so their cosines and sines need no square root (and no trigonometry).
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
    return "the S joint cannot point the rod at the platform point";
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
  // J⁻¹ by its adjugate: with J = [w1 × ρ, w2 × ρ, w3] (ρ = k − s), σ = ρ·w3 and μ = (w1 × w2)·ρ
  // its rows are (w2·w3) ρ − σ w2, σ w1 − (w1·w3) ρ and μ ρ over det J = σ μ.
  const V3& rho = l.rod;
  const double sigma = dot(rho, l.w3);
  const double mu = dot(cross(l.w1, l.w2), rho);
  const double det = sigma * mu;
  if (!(std::abs(det) > kCollapseTolerance * dot(rho, rho))) {
    return "the rod is aligned with the first axis of its S joint (singular S joint)";
  }
  const double inv_det = 1.0 / det;
  l.J_inv = {(inv_det * dot(l.w2, l.w3)) * rho - (inv_det * sigma) * l.w2,
             (inv_det * sigma) * l.w1 - (inv_det * dot(l.w1, l.w3)) * rho, (inv_det * mu) * rho};
  return nullptr;
}

const char* Spu2u1Module::evaluateActuators(const Vector2& y, Vector2& u, Matrix2* A) const {
  if (!y.allFinite()) return "y is not finite";
  const Pose P = platformPose(y);
  for (int i = 0; i < 2; ++i) {
    LegState l;
    if (const char* why = solveLeg(legs_[i], P, l)) return why;
    u[i] = l.stroke;
    if (!A) continue;
    for (int j = 0; j < 2; ++j) {
      const Twist& xi = j == y_u1_ ? P.xi1 : P.xi2;
      (*A)(i, j) = dot(l.J_inv.r2, pointVelocity(xi, l.k));
    }
  }
  return nullptr;
}

void Spu2u1Module::fail(const std::string& reason) const {
  throw NumericalError(source_.empty() ? spec().file_path : source_, moduleLabel(spec()), reason);
}

Vector2 Spu2u1Module::actuated(const Vector2& y) const {
  Vector2 u;
  if (const char* why = evaluateActuators(y, u, nullptr)) {
    fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
  }
  return u;
}

Vector2 Spu2u1Module::rodLengths(const Vector2& y) const {
  if (!y.allFinite()) fail("y is not finite");
  const Pose P = platformPose(y);
  Vector2 d;
  for (int i = 0; i < 2; ++i) {
    LegState l;
    if (const char* why = solveLeg(legs_[i], P, l)) {
      fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
    }
    d[i] = l.length;
  }
  return d;
}

Matrix2 Spu2u1Module::actuatorJacobian(const Vector2& y) const {
  Vector2 u;
  Matrix2 A;
  if (const char* why = evaluateActuators(y, u, &A)) {
    fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
  }
  return A;
}

std::vector<Vector2> Spu2u1Module::forwardSolutions(const Vector2& u) const {
  // Coarse seeds need more steps than the warm-started forward map.
  return detail::rootsOnTorus([&](Vector2& y) { return solveForward(u, y, 60); }, options_.seed_grid);
}

std::vector<VectorX> Spu2u1Module::assemblyModes(ConstVectorRef u) const {
  if (u.size() != 2 || !u.allFinite()) fail("assemblyModes needs 2 finite actuator values");
  std::vector<VectorX> out;
  for (const Vector2& y : forwardSolutions(u)) out.emplace_back(y);
  return out;
}

const char* Spu2u1Module::solveForward(const Vector2& u, Vector2& y, int max_iterations) const {
  return detail::dampedNewton2(
      [this](const Vector2& yy, Vector2& uu, Matrix2* A) { return evaluateActuators(yy, uu, A); }, u, y, max_iterations,
      options_.tolerance, kCollapseTolerance);
}

// Reads the geometry from the URDF with a named ModelError for each way it can fail to be a
// 2-SPU+1U: a long, linear sequence of checks, which split up would only scatter.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
Spu2u1Module::Spu2u1Module(const ModuleSpec& spec, const std::string& source_file, const Spu2u1Options& options)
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
  if (file.empty()) throw ModelError(source_file, who, "a 2-SPU+1U module needs a file_path to its URDF");
  if (spec.spanning_tree.size() != kJoints) {
    throw ModelError(source_file, who,
                     "a 2-SPU+1U module has 8 spanning-tree joints (the two U joints and per leg B1, B2, Act), not " +
                         count(spec.spanning_tree));
  }
  if (spec.independent.size() != 2) {
    throw ModelError(source_file, who,
                     "a 2-SPU+1U module has two independent joints (the U), not " + count(spec.independent));
  }
  if (spec.active.size() != 2) {
    throw ModelError(source_file, who, "a 2-SPU+1U module has two active joints (the rods), not " + count(spec.active));
  }
  detail::requireJointsInSpanningTree(spec, source_file, who);

  const Model model = loadUrdf(file);
  const auto bad = [&](const std::string& reason) { throw ModelError(file, who, reason + "; not a 2-SPU+1U"); };
  const auto misfit = [&](const std::string& reason) { throw NotClosedForm(file, who, reason); };
  for (const std::string& j : spec.spanning_tree) {
    if (std::none_of(model.joint_name.begin(), model.joint_name.end(), [&](const std::string& n) { return n == j; })) {
      bad("joint '" + j + "' is not in the URDF");
    }
  }
  const auto coord = [&](int body) { return body <= 0 ? -1 : indexOf(spec.spanning_tree, model.joint_name[body]); };
  const auto revolute = [&](int body) { return model.joint_type[body] == JointType::Revolute; };
  const auto inModule = [&](int body) { return coord(body) >= 0; };

  // The central U: the independent joint whose parent is outside the module carries the other.
  const int j0 = model.jointIndex(spec.independent[0]);
  const int j1 = model.jointIndex(spec.independent[1]);
  const int u1 = coord(model.parent[j0]) < 0 ? j0 : j1;
  const int u2 = u1 == j0 ? j1 : j0;
  const int base = model.parent[u1];
  if (coord(base) >= 0 || model.parent[u2] != u1) {
    bad("the independent joints '" + spec.independent[0] + "' and '" + spec.independent[1] +
        "' must form a chain from the module's base link");
  }
  if (!revolute(u1) || !revolute(u2)) bad("the U joints must be revolute");
  y_u1_ = u1 == j0 ? 0 : 1;
  y_u2_ = 1 - y_u1_;
  i_u1_ = coord(u1);
  i_u2_ = coord(u2);
  X_u1_ = model.joint_placement[u1];
  X_u2_ = model.joint_placement[u2];
  a_u1_ = model.axis[u1];
  a_u2_ = model.axis[u2];
  xi_u1_ = revoluteTwist(X_u1_.R * a_u1_, X_u1_.p);
  {
    Matrix3 cross_a;
    cross_a << 0.0, -a_u1_.z(), a_u1_.y(), a_u1_.z(), 0.0, -a_u1_.x(), -a_u1_.y(), a_u1_.x(), 0.0;
    const Vector3 ra = X_u1_.R * a_u1_;
    u1_frame_ = {X_u1_.R * X_u2_.R, X_u1_.R * cross_a * X_u2_.R, ra * (X_u2_.R.transpose() * a_u1_).transpose()};
    u1_origin_ = {X_u1_.R * X_u2_.p, X_u1_.R * a_u1_.cross(X_u2_.p), a_u1_.dot(X_u2_.p) * ra};
    for (int j = 0; j < 3; ++j) u1_axis_[j] = u1_frame_[j] * a_u2_;
  }
  base_link_ = model.body_name[base];
  platform_link_ = model.body_name[u2];
  for (int b : model.children[u1]) {
    if (b != u2 && inModule(b)) {
      bad("'" + model.joint_name[b] + "' hangs from the link of U joint '" + model.joint_name[u1] + "'");
    }
  }
  for (int b : model.children[u2]) {
    if (inModule(b)) bad("'" + model.joint_name[b] + "' hangs from the platform; the legs end in spherical cut joints");
  }

  std::vector<LegRoles> chains;
  for (int b : model.children[base]) {
    if (b == u1 || !inModule(b)) continue;
    LegRoles c;
    c.b1 = b;
    const auto moduleChildren = [&](int body) {
      std::vector<int> out;
      for (int k : model.children[body]) {
        if (inModule(k)) out.push_back(k);
      }
      return out;
    };
    const std::vector<int> k1 = moduleChildren(b);
    if (!revolute(b) || k1.size() != 1) {
      bad("'" + model.joint_name[b] + "' must be a revolute with one child joint (B_i1)");
    }
    c.b2 = k1[0];
    const std::vector<int> k2 = moduleChildren(c.b2);
    if (!revolute(c.b2) || k2.size() != 1) {
      bad("'" + model.joint_name[c.b2] + "' must be a revolute with one child joint (B_i2)");
    }
    c.act = k2[0];
    if (model.joint_type[c.act] != JointType::Prismatic || !moduleChildren(c.act).empty()) {
      bad("'" + model.joint_name[c.act] + "' must be a prismatic rod ending the leg (Act_i)");
    }
    chains.push_back(c);
  }
  if (chains.size() != 2) bad("the base link must carry exactly two legs B_i1-B_i2-Act_i besides the U");

  Data data(model);
  forwardKinematics(model, data, model.neutral());
  const SE3 base_inv = data.oMi[base].inverse();
  for (SE3& T : data.oMi) T = base_inv * T;
  const SE3& T_p0 = data.oMi[u2];

  length_scale_ = 0.0;
  for (const LegRoles& c : chains) {
    length_scale_ = std::max(length_scale_, (data.oMi[c.act].p - data.oMi[c.b1].p).norm());
  }
  if (!(length_scale_ > 0.0)) bad("the rods have zero length at q = 0");
  if ((X_u1_.R * a_u1_).cross(X_u1_.R * X_u2_.R * a_u2_).norm() < 1e-6) bad("the two U axes are parallel");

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
    const SE3& X1 = model.joint_placement[b1];
    const SE3& X12 = model.joint_placement[b2];
    if (X12.p.norm() > kCollapseTolerance * length_scale_) {
      misfit("'" + model.joint_name[b1] + "' and '" + model.joint_name[b2] + "' do not share their origin (" +
             str(X12.p.norm()) + " m apart): no spherical joint at the base");
    }
    leg.s = X1.p;
    leg.R1 = X1.R;
    leg.a1 = model.axis[b1];
    leg.R12 = X12.R;
    leg.a2 = model.axis[b2];
    if (leg.a1.cross(leg.R12 * leg.a2).norm() < 1e-6) {
      misfit("'" + model.joint_name[b1] + "' and '" + model.joint_name[b2] + "' have parallel axes");
    }
    leg.o = model.joint_placement[act].p;
    leg.a = model.joint_placement[act].R * model.axis[act];
    const double oa = leg.o.dot(leg.a);
    if (std::abs(oa) < 0.5 * leg.o.norm()) {
      misfit("the rod '" + spec.active[i] + "' does not point away from its S joint");
    }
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
    // The rod end at q = 0 is a point of the platform.
    leg.f = T_p0.inverse().act(data.oMi[act].p);
    const Vector3 l0 = leg.R12 * leg.o;
    const Vector3 w = leg.a1.cross(leg.R12 * leg.a2);
    const double side = w.dot(l0) / (w.norm() * l0.norm());
    if (std::abs(side) < 1e-6) misfit("the S joint of rod '" + spec.active[i] + "' is singular at q = 0");
    leg.u_branch = side > 0.0 ? 1.0 : -1.0;
  }

  // The reference configuration must close at q = 0 and be no actuation singularity.
  ModuleState s0 = Submechanism::createState();
  const Vector2 zero = Vector2::Zero();
  try {
    closeAt(zero, zero, s0);
  } catch (const NumericalError& e) {
    misfit(std::string("y = 0 is outside the workspace: ") + e.reason());
  }
  if (s0.q.cwiseAbs().maxCoeff() > 1e-9) {
    misfit("the closed form does not reproduce q = 0 at y = 0 (off by " + str(s0.q.cwiseAbs().maxCoeff()) + ")");
  }
  const Matrix2 A0 = s0.Gu;
  const Eigen::JacobiSVD<Matrix2> svd(A0);
  if (!(svd.singularValues()[1] > 1e-6 * svd.singularValues()[0])) {
    bad("the rods do not determine the platform at q = 0 (singular actuator Jacobian): do the rods end on link '" +
        platform_link_ + "'?");
  }
}

ModuleState Spu2u1Module::createState() const {
  ModuleState s = Submechanism::createState();
  const Vector2 zero = Vector2::Zero();
  closeAt(zero, zero, s);
  return s;
}

void Spu2u1Module::closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const {
  if (y.size() != 2 || yd.size() != 2) fail("closure needs y and ẏ of size 2");
  const Vector2 y2 = y;
  const Vector2 yd2 = yd;
  closeAt(y2, yd2, s);
}

void Spu2u1Module::closeAt(const Vector2& y, const Vector2& yd, ModuleState& s) const {
  if (!y.allFinite() || !yd.allFinite()) fail("y or ẏ is not finite");
  const Pose P = platformPose(y);
  const Twist V_P = yd[y_u1_] * P.xi1 + yd[y_u2_] * P.xi2;
  // The platform's acceleration at ÿ = 0: the U₂ screw turns with the U₁ link.
  const Twist A_P = (yd[y_u1_] * yd[y_u2_]) * cross(P.xi1, P.xi2);

  // Everything goes into locals first, so that s stays untouched if y is outside the workspace.
  VectorQ q = VectorQ::Zero();
  VectorQ g = VectorQ::Zero();
  MatrixG G = MatrixG::Zero();
  q[i_u1_] = y[y_u1_];
  q[i_u2_] = y[y_u2_];
  G(i_u1_, y_u1_) = 1.0;
  G(i_u2_, y_u2_) = 1.0;

  // The legs are independent; solved side by side, so that their (long, latency bound) chains of
  // square roots and divisions overlap.
  std::array<LegState, 2> legs;
  for (int i = 0; i < 2; ++i) {
    if (const char* why = solveLeg(legs_[i], P, legs[i])) {
      fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
    }
  }
  for (int i = 0; i < 2; ++i) {
    const Leg& leg = legs_[i];
    const LegState& l = legs[i];
    for (int j = 0; j < 2; ++j) {
      const V3 x = l.J_inv * pointVelocity(j == y_u1_ ? P.xi1 : P.xi2, l.k);
      G(leg.iB1, j) = x.x;
      G(leg.iB2, j) = x.y;
      G(leg.iAct, j) = x.z;
    }
    // g: k̈ = J q̈ + J̇ q̇ equals the platform point's acceleration at ÿ = 0. The chain B_i1, B_i2,
    // Act_i about s: the rod turns with ω = ḃ1 w1 + ḃ2 w2 and slides at ḋ along w3, so
    // J̇ q̇ = ḃ1 ḃ2 (w1 × w2) × (k − s) + ḋ ω × w3 + ω × k̇.
    const V3 v_k = pointVelocity(V_P, l.k);
    const V3 rate = l.J_inv * v_k;
    const V3 w_rod = rate.x * l.w1 + rate.y * l.w2;
    const V3 dw_bias = (rate.x * rate.y) * cross(l.w1, l.w2);
    const V3 a_k = A_P.v + cross(A_P.w, l.k) + cross(V_P.w, v_k);
    const V3 acc = l.J_inv * (a_k - rate.z * cross(w_rod, l.w3) - cross(dw_bias, l.rod) - cross(w_rod, v_k));
    g[leg.iB1] = acc.x;
    g[leg.iB2] = acc.y;
    g[leg.iAct] = acc.z;
  }
  for (int i = 0; i < 2; ++i) {
    const Leg& leg = legs_[i];
    const LegState& l = legs[i];
    q[leg.iB1] = angleOf(l.sin_b[0], l.cos_b[0]);
    q[leg.iB2] = angleOf(l.sin_b[1], l.cos_b[1]);
    q[leg.iAct] = l.stroke;
  }

  s.y = y;
  s.q = q;
  s.G = G;
  s.g = g;
  updateActuatorJacobian(s);
}

void Spu2u1Module::independentFromActuated(ConstVectorRef u, ModuleState& s) const {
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

namespace {

// The module as NUMERICAL: a spherical cut joint at each rod end (the origin of the Act_i child
// link), constraining its three translations relative to the platform link.
SubmechanismPtr numericalSpu(const ModuleSpec& spec, const std::string& source_file, const std::string& why) {
  const Model model = loadUrdf(spec.file_path);
  const int j0 = model.jointIndex(spec.independent[0]);
  const int j1 = model.jointIndex(spec.independent[1]);
  const int platform = model.parent[j1] == j0 ? j1 : j0;
  ModuleSpec num = spec;
  num.type = "NUMERICAL";
  num.loop_constraints.clear();
  for (const std::string& a : spec.active) {
    LoopConstraintSpec lc;
    lc.cut_joint = a + "_rod_end";
    lc.predecessor_body = model.body_name[model.jointIndex(a)];
    lc.successor_body = model.body_name[platform];
    for (int k = 0; k < 3; ++k) {
      ConstraintAxis ax;
      ax.name = std::string("translation ") + "xyz"[k];
      ax.axis[3 + k] = 1.0;
      lc.axes.push_back(ax);
    }
    num.loop_constraints.push_back(lc);
  }
  const bool is_tree = model.nv > static_cast<int>(spec.spanning_tree.size());
  std::string tree_file;
  if (is_tree) {
    tree_file = spec.file_path;
    num.file_path.clear();
  }
  auto mod = std::make_shared<NumericalModule>(num, source_file, tree_file);
  mod->addNote(moduleLabel(spec) + ": " + why +
               "; closed numerically with spherical cut joints (three translations) at the rod ends instead");
  return mod;
}

}  // namespace

SubmechanismPtr createSpu2u1Module(const ModuleSpec& spec, const std::string& source_file) {
  try {
    return std::make_shared<Spu2u1Module>(spec, source_file);
  } catch (const Spu2u1Module::NotClosedForm& e) {
    return numericalSpu(spec, source_file, e.reason());
  }
}

}  // namespace spindle
