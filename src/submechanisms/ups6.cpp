#include "spindle/submechanisms/ups6.hpp"

#include "module_geometry.hpp"
#include "stewart_common.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"
#include "spindle/submechanisms/numerical.hpp"

namespace spindle {

namespace {

using detail::indexOf;
using detail::moduleLabel;
using detail::pointAcceleration;
using detail::pointAlong;
using detail::pointVelocity;
using detail::revoluteTwist;
using detail::rotation;
using detail::str;
using detail::withinLimits;

constexpr int kLegs = 6;
constexpr int kJoints = 6 + 3 * kLegs;  // the platform chain and U_i1, U_i2, P_i per leg
using VectorQ = Eigen::Matrix<double, kJoints, 1>;
using MatrixG = Eigen::Matrix<double, kJoints, 6>;

// Below this [× length scale] a distance has collapsed: singular configuration or workspace edge.
constexpr double kCollapseTolerance = 1e-9;

struct LegRoles {
  int u1 = -1, u2 = -1, act = -1;
};

}  // namespace

struct Ups6Module::Pose : detail::PlatformPose {};

// One leg for a platform pose (base frame).
struct Ups6Module::LegState {
  Vector3 k;  // rod end = platform point
  double length = 0.0, stroke = 0.0;
  double u1 = 0.0, u2 = 0.0;
  Vector3 w1, w2, w3;  // U axes and rod axis
  Matrix3 Jinv;        // of J = [w1 × (k − b), w2 × (k − b), w3]
};

Ups6Module::Pose Ups6Module::pose(const Vector6& y) const { return Pose{detail::platformPoseOf(chain_, y)}; }

SE3 Ups6Module::platformPose(const Vector6& y) const {
  if (!y.allFinite()) fail("y is not finite");
  return pose(y).T;
}

const char* Ups6Module::solveLeg(const Leg& leg, const Pose& P, LegState& l) const {
  const double tiny = kCollapseTolerance * length_scale_;
  l.k = P.T.act(leg.p);
  const Vector3 rod = l.k - leg.b;
  l.length = rod.norm();
  // The stroke from ‖o + d a‖ = ℓ.
  const double oa = leg.o.dot(leg.a);
  const double disc = oa * oa - leg.o.squaredNorm() + l.length * l.length;
  if (!(disc > tiny * tiny)) return "the rod cannot reach the platform point (below its minimum length)";
  l.stroke = -oa + leg.stroke_sign * std::sqrt(disc);
  const Vector3 a2 = leg.R12 * leg.a2;
  const Vector3 rod_end = leg.R12 * (leg.o + l.stroke * leg.a);
  if (!pointAlong(leg.a1, a2, rod_end, leg.R1.transpose() * rod, leg.u_branch, l.u1, l.u2)) {
    return "the U joint cannot point the rod at the platform point";
  }
  const Matrix3 R_u1 = leg.R1 * rotation(leg.a1, l.u1);
  l.w1 = leg.R1 * leg.a1;
  l.w2 = R_u1 * a2;
  l.w3 = R_u1 * rotation(a2, l.u2) * leg.R12 * leg.a;
  Matrix3 J;
  J << l.w1.cross(rod), l.w2.cross(rod), l.w3;
  const double det = J.determinant();
  if (!(std::abs(det) > kCollapseTolerance * rod.squaredNorm())) {
    return "the rod is aligned with the first axis of its U joint (singular U joint)";
  }
  l.Jinv = J.inverse();
  if (options_.enforce_leg_limits) {
    if (l.stroke < leg.lim_act.lower - detail::kLimitSlack) {
      return "the rod would be too short (stroke below its lower limit)";
    }
    if (l.stroke > leg.lim_act.upper + detail::kLimitSlack) {
      return "the rod would be too long (stroke above its upper limit)";
    }
    if (!withinLimits(leg.lim1, l.u1) || !withinLimits(leg.lim2, l.u2)) return "a U angle would leave its joint limits";
  }
  return nullptr;
}

const char* Ups6Module::evaluateActuators(const Vector6& y, Vector6& u, Matrix6* A, int* bad_leg) const {
  if (!y.allFinite()) return "y is not finite";
  const Pose P = pose(y);
  for (int i = 0; i < kLegs; ++i) {
    LegState l;
    if (const char* why = solveLeg(legs_[static_cast<std::size_t>(i)], P, l)) {
      if (bad_leg) *bad_leg = i;
      return why;
    }
    u[i] = l.stroke;
    if (!A) continue;
    for (std::size_t k = 0; k < chain_.size(); ++k) {
      (*A)(i, chain_[k].yi) = l.Jinv.row(2).dot(pointVelocity(P.S[k], l.k));
    }
  }
  return nullptr;
}

void Ups6Module::fail(const std::string& reason) const {
  throw NumericalError(source_.empty() ? spec().file_path : source_, moduleLabel(spec()), reason);
}

void Ups6Module::failAt(const Vector6& y, const char* why, int bad_leg) const {
  std::string where;
  if (bad_leg >= 0) {
    where = "leg " + std::to_string(bad_leg + 1) + " ('" + spec().active[static_cast<std::size_t>(bad_leg)] + "'): ";
  }
  fail("y = " + detail::vec6(y) + " is outside the workspace: " + where + why);
}

Vector6 Ups6Module::actuated(const Vector6& y) const {
  Vector6 u;
  int bad = -1;
  if (const char* why = evaluateActuators(y, u, nullptr, &bad)) failAt(y, why, bad);
  return u;
}

Vector6 Ups6Module::rodLengths(const Vector6& y) const {
  if (!y.allFinite()) fail("y is not finite");
  const Pose P = pose(y);
  Vector6 d;
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    d[static_cast<Eigen::Index>(i)] = (P.T.act(legs_[i].p) - legs_[i].b).norm();
  }
  return d;
}

Matrix6 Ups6Module::actuatorJacobian(const Vector6& y) const {
  Vector6 u;
  Matrix6 A;
  int bad = -1;
  if (const char* why = evaluateActuators(y, u, &A, &bad)) failAt(y, why, bad);
  return A;
}

double Ups6Module::inverseConditionNumber(const Vector6& y) const {
  const Eigen::JacobiSVD<Matrix6> svd(actuatorJacobian(y));
  const Vector6& sv = svd.singularValues();
  return sv[0] > 0.0 ? sv[5] / sv[0] : 0.0;
}

const char* Ups6Module::solveForward(const Vector6& u, Vector6& y) const {
  return detail::dampedNewton6(
      [this](const Vector6& yy, Vector6& uu, Matrix6* A) { return evaluateActuators(yy, uu, A); }, u, y,
      options_.max_iterations, options_.tolerance);
}

std::vector<SE3> Ups6Module::platformPoses(const Vector6& u) const {
  if (!u.allFinite()) fail("platformPoses needs finite rod strokes");
  detail::StewartLegs legs;
  for (int i = 0; i < kLegs; ++i) {
    const Leg& leg = legs_[static_cast<std::size_t>(i)];
    legs.a[i] = leg.b;
    legs.b[i] = leg.p;
    legs.length[i] = (leg.o + u[i] * leg.a).norm();
  }
  return detail::platformAssemblies(legs, platformPose(Vector6::Zero()), length_scale_);
}

std::vector<VectorX> Ups6Module::assemblyModes(ConstVectorRef u) const {
  if (u.size() != 6 || !u.allFinite()) fail("assemblyModes needs 6 finite rod strokes");
  const Vector6 u6 = u;
  return detail::modesInWorkspace(
      chain_, platformPoses(u6), u6, length_scale_,
      [this](const Vector6& y, Vector6& uy) { return evaluateActuators(y, uy, nullptr); },
      [this](const Vector6& uu, Vector6& y) { return solveForward(uu, y); },
      [this](const Vector6& y) { return pose(y).T; });
}

ModuleState Ups6Module::createState() const {
  ModuleState s = Submechanism::createState();
  const Vector6 zero = Vector6::Zero();
  closeAt(zero, zero, s);
  return s;
}

void Ups6Module::closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const {
  if (y.size() != 6 || yd.size() != 6) fail("closure needs y and ẏ of size 6");
  const Vector6 y6 = y;
  const Vector6 yd6 = yd;
  closeAt(y6, yd6, s);
}

void Ups6Module::closeAt(const Vector6& y, const Vector6& yd, ModuleState& s) const {
  if (!y.allFinite() || !yd.allFinite()) fail("y or ẏ is not finite");
  const Pose P = pose(y);
  Motion V_P;
  Motion A_P;
  std::array<Motion, 6> S_y;  // the chain's twists in y order
  detail::platformMotion(chain_, P, yd, V_P, A_P, S_y);

  VectorQ q = VectorQ::Zero();
  VectorQ g = VectorQ::Zero();
  MatrixG G = MatrixG::Zero();
  for (const ChainJoint& c : chain_) {
    q[c.coord] = y[c.yi];
    G(c.coord, c.yi) = 1.0;
  }

  for (std::size_t i = 0; i < legs_.size(); ++i) {
    const Leg& leg = legs_[i];
    LegState l;
    if (const char* why = solveLeg(leg, P, l)) failAt(y, why, static_cast<int>(i));
    q[leg.iU1] = l.u1;
    q[leg.iU2] = l.u2;
    q[leg.iAct] = l.stroke;
    for (int j = 0; j < 6; ++j) {
      const Vector3 x = l.Jinv * pointVelocity(S_y[static_cast<std::size_t>(j)], l.k);
      G(leg.iU1, j) = x[0];
      G(leg.iU2, j) = x[1];
      G(leg.iAct, j) = x[2];
    }
    // g: k̈ of the rod (J ẍ + bias) equals the platform point's acceleration at ÿ = 0.
    const Vector3 v_k = pointVelocity(V_P, l.k);
    const Vector3 x = l.Jinv * v_k;
    const Motion xi1 = revoluteTwist(l.w1, leg.b);
    const Motion xi2 = revoluteTwist(l.w2, leg.b);
    const Motion xi3(Vector3::Zero(), l.w3);
    const Motion V1 = x[0] * xi1;
    const Motion V2 = V1 + x[1] * xi2;
    const Motion V_A = V2 + x[2] * xi3;
    const Motion bias = x[1] * V1.cross(xi2) + x[2] * V2.cross(xi3);
    const Vector3 acc = l.Jinv * (pointAcceleration(A_P, V_P, l.k) - pointVelocity(bias, l.k) - V_A.w.cross(v_k));
    g[leg.iU1] = acc[0];
    g[leg.iU2] = acc[1];
    g[leg.iAct] = acc[2];
  }

  s.y = y;
  s.q = q;
  s.G = G;
  s.g = g;
  updateActuatorJacobian(s);
}

void Ups6Module::independentFromActuated(ConstVectorRef u, ModuleState& s) const {
  if (u.size() != 6) fail("independentFromActuated needs u of size 6");
  const Vector6 u6 = u;
  if (!u6.allFinite()) fail("actuator values u are not finite");
  Vector6 y = s.y.size() == 6 && s.y.allFinite() ? Vector6(s.y) : Vector6::Zero();
  if (const char* why = solveForward(u6, y)) fail("actuator values u = " + detail::vec6(u6) + " m: " + why);
  const Vector6 zero = Vector6::Zero();
  closeAt(y, zero, s);
}

// Reads the geometry from the URDF with a named ModelError for each way it can fail to be a
// 6-UPS: a long, linear sequence of checks, which split up would only scatter.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
Ups6Module::Ups6Module(const ModuleSpec& spec, const std::string& source_file, const Ups6Options& options)
    : Submechanism(spec, kJoints, kJoints, 6, 6, kLegs,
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
  if (file.empty()) throw ModelError(source_file, who, "a 6-UPS module needs a file_path to its URDF");
  if (spec.spanning_tree.size() != kJoints) {
    throw ModelError(source_file, who,
                     "a 6-UPS module has 24 spanning-tree joints (six platform joints and per leg U1, U2, P), not " +
                         count(spec.spanning_tree));
  }
  if (spec.independent.size() != 6) {
    throw ModelError(source_file, who,
                     "a 6-UPS module has six independent joints (the platform chain), not " + count(spec.independent));
  }
  if (spec.active.size() != kLegs) {
    throw ModelError(source_file, who, "a 6-UPS module has six active joints (the rods), not " + count(spec.active));
  }
  detail::requireJointsInSpanningTree(spec, source_file, who);

  const Model model = loadUrdf(file);
  const auto bad = [&](const std::string& reason) { throw ModelError(file, who, reason + "; not a 6-UPS"); };
  const auto misfit = [&](const std::string& reason) { throw NotClosedForm(file, who, reason); };
  for (const std::string& j : spec.spanning_tree) {
    if (std::none_of(model.joint_name.begin(), model.joint_name.end(), [&](const std::string& n) { return n == j; })) {
      bad("joint '" + j + "' is not in the URDF");
    }
  }
  const auto coord = [&](int body) { return body <= 0 ? -1 : indexOf(spec.spanning_tree, model.joint_name[body]); };
  const auto inModule = [&](int body) { return coord(body) >= 0; };
  const auto revolute = [&](int body) { return model.joint_type[body] == JointType::Revolute; };
  const auto prismatic = [&](int body) { return model.joint_type[body] == JointType::Prismatic; };
  const auto moduleChildren = [&](int body) {
    std::vector<int> out;
    for (int k : model.children[body]) {
      if (inModule(k)) out.push_back(k);
    }
    return out;
  };
  const detail::PlatformChainRoles roles = detail::readPlatformChain(model, spec, chain_, bad);
  const int first = roles.first;
  const int base = roles.base;
  const int platform = roles.platform;
  base_link_ = model.body_name[base];
  platform_link_ = model.body_name[platform];

  std::vector<LegRoles> chains;
  for (int b : model.children[base]) {
    if (b == first || !inModule(b)) continue;
    LegRoles c;
    c.u1 = b;
    const std::vector<int> k1 = moduleChildren(b);
    if (!revolute(b) || k1.size() != 1) {
      bad("'" + model.joint_name[b] + "' must be a revolute with one child joint (U_i1)");
    }
    c.u2 = k1[0];
    const std::vector<int> k2 = moduleChildren(c.u2);
    if (!revolute(c.u2) || k2.size() != 1) {
      bad("'" + model.joint_name[c.u2] + "' must be a revolute with one child joint (U_i2)");
    }
    c.act = k2[0];
    if (!prismatic(c.act) || !moduleChildren(c.act).empty()) {
      bad("'" + model.joint_name[c.act] + "' must be a prismatic rod ending the leg (P_i)");
    }
    chains.push_back(c);
  }
  if (chains.size() != kLegs) {
    bad("the base link '" + base_link_ +
        "' must carry exactly six legs U_i1-U_i2-P_i besides the platform chain, not " + std::to_string(chains.size()));
  }

  Data data(model);
  forwardKinematics(model, data, model.neutral());
  const SE3 base_inv = data.oMi[base].inverse();
  for (SE3& T : data.oMi) T = base_inv * T;
  const SE3 T_p0_inv = data.oMi[platform].inverse();

  length_scale_ = 0.0;
  for (const LegRoles& c : chains) {
    length_scale_ = std::max(length_scale_, (data.oMi[c.act].p - data.oMi[c.u1].p).norm());
  }
  if (!(length_scale_ > 0.0)) bad("the rods have zero length at q = 0");

  for (std::size_t i = 0; i < legs_.size(); ++i) {
    const std::string& rod = spec.active[i];
    const int act = model.jointIndex(rod);
    const auto chain = std::find_if(chains.begin(), chains.end(), [&](const LegRoles& c) { return c.act == act; });
    if (chain == chains.end()) bad("active joint '" + rod + "' is not the rod of a leg");
    Leg& leg = legs_[i];
    const int u1 = chain->u1;
    const int u2 = chain->u2;
    leg.iU1 = coord(u1);
    leg.iU2 = coord(u2);
    leg.iAct = coord(act);
    leg.lim1 = model.limits[u1];
    leg.lim2 = model.limits[u2];
    leg.lim_act = model.limits[act];
    const SE3& X1 = model.joint_placement[u1];
    const SE3& X12 = model.joint_placement[u2];
    if (X12.p.norm() > kCollapseTolerance * length_scale_) {
      misfit("'" + model.joint_name[u1] + "' and '" + model.joint_name[u2] + "' do not share their origin (" +
             str(X12.p.norm()) + " m apart): no universal joint at the base");
    }
    leg.b = X1.p;
    leg.R1 = X1.R;
    leg.a1 = model.axis[u1];
    leg.R12 = X12.R;
    leg.a2 = model.axis[u2];
    if (leg.a1.cross(leg.R12 * leg.a2).norm() < 1e-6) {
      misfit("'" + model.joint_name[u1] + "' and '" + model.joint_name[u2] + "' have parallel axes");
    }
    leg.o = model.joint_placement[act].p;
    leg.a = model.joint_placement[act].R * model.axis[act];
    const double oa = leg.o.dot(leg.a);
    if (std::abs(oa) < 0.5 * leg.o.norm()) misfit("the rod '" + rod + "' does not point away from its U joint");
    leg.stroke_sign = oa > 0.0 ? 1.0 : -1.0;
    // The rod end at q = 0 is a point of the platform.
    leg.p = T_p0_inv.act(data.oMi[act].p);
    const Vector3 l0 = leg.R12 * leg.o;
    const Vector3 w = leg.a1.cross(leg.R12 * leg.a2);
    const double side = w.dot(l0) / (w.norm() * l0.norm());
    if (std::abs(side) < 1e-6) misfit("the U joint of rod '" + rod + "' is singular at q = 0");
    leg.u_branch = side > 0.0 ? 1.0 : -1.0;
  }

  // The chain must move the platform in six independent directions at q = 0.
  const Pose P0 = pose(Vector6::Zero());
  Matrix6 S0;
  for (std::size_t k = 0; k < chain_.size(); ++k) S0.col(static_cast<Eigen::Index>(k)) = P0.S[k].toVector();
  const Eigen::JacobiSVD<Matrix6> svd_chain(S0);
  if (!(svd_chain.singularValues()[5] > 1e-6 * svd_chain.singularValues()[0])) {
    bad("the six platform joints do not move the platform in six independent directions at q = 0");
  }

  // The reference configuration must close at q = 0 and be no actuation singularity.
  ModuleState s0 = Submechanism::createState();
  const Vector6 zero = Vector6::Zero();
  try {
    closeAt(zero, zero, s0);
  } catch (const NumericalError& e) {
    misfit(std::string("y = 0 is outside the workspace: ") + e.reason());
  }
  if (s0.q.cwiseAbs().maxCoeff() > 1e-9) {
    misfit("the closed form does not reproduce q = 0 at y = 0 (off by " + str(s0.q.cwiseAbs().maxCoeff()) + ")");
  }
  const Matrix6 A0 = s0.Gu;
  const Eigen::JacobiSVD<Matrix6> svd(A0);
  if (!(svd.singularValues()[5] > 1e-6 * svd.singularValues()[0])) {
    bad("the rods do not determine the platform at q = 0 (singular actuator Jacobian): do the rods end on link '" +
        platform_link_ + "'?");
  }
}

namespace {

// The module as NUMERICAL: the rod end of leg i is the origin of the P_i child link.
SubmechanismPtr numericalUps(const ModuleSpec& spec, const std::string& source_file, const std::string& why) {
  const Model model = loadUrdf(spec.file_path);
  std::vector<std::string> rod_ends;
  for (const std::string& a : spec.active) rod_ends.push_back(model.body_name[model.jointIndex(a)]);
  return detail::numericalStewart(spec, source_file, model, rod_ends, why);
}

}  // namespace

SubmechanismPtr createUps6Module(const ModuleSpec& spec, const std::string& source_file) {
  try {
    return std::make_shared<Ups6Module>(spec, source_file);
  } catch (const Ups6Module::NotClosedForm& e) {
    return numericalUps(spec, source_file, e.reason());
  }
}

}  // namespace spindle
