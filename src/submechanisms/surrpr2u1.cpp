#include "spindle/submechanisms/surrpr2u1.hpp"

#include "damped_newton.hpp"
#include "module_geometry.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"
#include "spindle/submechanisms/numerical.hpp"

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
using Vector7 = Eigen::Matrix<double, 7, 1>;

constexpr int kJoints = 16;  // the U and per side crank, actuator pivot, rod, two U joints of the coupler
using VectorQ = Eigen::Matrix<double, kJoints, 1>;
using MatrixG = Eigen::Matrix<double, kJoints, 2>;

// Below this [× length scale] a distance has collapsed: singular configuration or workspace edge.
constexpr double kCollapseTolerance = 1e-9;
// Reciprocal condition number of the per-side velocity systems below which the side is singular.
constexpr double kSingularRcond = 1e-10;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The bodies of one side, as URDF body (= joint) indices.
struct SideRoles {
  int crank = -1, pivot = -1, act = -1, e1 = -1, e2 = -1, r1 = -1, r2 = -1;
};

struct Topology {
  int u1 = -1, u2 = -1, base = -1;
  std::array<SideRoles, 2> sides;  // in spec.active order
};

// Reads the module's joints off the URDF tree, with a named ModelError for each way it can fail to
// be a 2-SU[RRPR]+1U: a linear sequence of checks, which split up would only scatter.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
Topology findTopology(const Model& model, const Data& data0, const ModuleSpec& spec, const std::string& source_file) {
  const std::string who = moduleLabel(spec);
  const std::string& file = spec.file_path;
  const auto count = [](const std::vector<std::string>& v) { return std::to_string(v.size()); };
  if (spec.spanning_tree.size() != kJoints) {
    throw ModelError(source_file, who,
                     "a 2-SU[RRPR]+1U module has 16 spanning-tree joints (the U and per side crank, actuator pivot, "
                     "rod and the coupler's two U joints), not " +
                         count(spec.spanning_tree));
  }
  if (spec.independent.size() != 2) {
    throw ModelError(source_file, who,
                     "a 2-SU[RRPR]+1U module has two independent joints (the U), not " + count(spec.independent));
  }
  if (spec.active.size() != 2) {
    throw ModelError(source_file, who,
                     "a 2-SU[RRPR]+1U module has two active joints (the rods), not " + count(spec.active));
  }
  detail::requireJointsInSpanningTree(spec, source_file, who);
  const auto bad = [&](const std::string& reason) { throw ModelError(file, who, reason + "; not a 2-SU[RRPR]+1U"); };
  for (const std::string& j : spec.spanning_tree) {
    if (std::none_of(model.joint_name.begin(), model.joint_name.end(), [&](const std::string& n) { return n == j; })) {
      bad("joint '" + j + "' is not in the URDF");
    }
  }
  const auto coord = [&](int body) { return body <= 0 ? -1 : indexOf(spec.spanning_tree, model.joint_name[body]); };
  const auto revolute = [&](int body) { return model.joint_type[body] == JointType::Revolute; };
  const auto moduleChildren = [&](int body) {
    std::vector<int> out;
    for (int k : model.children[body]) {
      if (coord(k) >= 0) out.push_back(k);
    }
    return out;
  };
  const auto onlyChild = [&](int body, const char* role) {
    const std::vector<int> k = moduleChildren(body);
    if (k.size() != 1 || !revolute(k[0])) {
      bad("'" + model.joint_name[body] + "' must carry exactly one revolute joint (" + role + ")");
    }
    return k[0];
  };

  Topology t;
  const int j0 = model.jointIndex(spec.independent[0]);
  const int j1 = model.jointIndex(spec.independent[1]);
  t.u1 = coord(model.parent[j0]) < 0 ? j0 : j1;
  t.u2 = t.u1 == j0 ? j1 : j0;
  t.base = model.parent[t.u1];
  if (coord(t.base) >= 0 || model.parent[t.u2] != t.u1) {
    bad("the independent joints '" + spec.independent[0] + "' and '" + spec.independent[1] +
        "' must form a chain from the module's base link");
  }
  if (!revolute(t.u1) || !revolute(t.u2)) bad("the U joints must be revolute");
  if (moduleChildren(t.u1).size() != 1) bad("only the second U joint may hang from the first");

  // Coupler chains from the platform: E1 - E2 - R1 - R2.
  std::vector<SideRoles> couplers;
  for (int b : moduleChildren(t.u2)) {
    if (!revolute(b)) bad("'" + model.joint_name[b] + "' on the platform must be revolute (coupler U)");
    SideRoles c;
    c.e1 = b;
    c.e2 = onlyChild(c.e1, "the coupler's platform U");
    c.r1 = onlyChild(c.e2, "the coupler's rod-end U");
    c.r2 = onlyChild(c.r1, "the coupler's rod-end U");
    if (!moduleChildren(c.r2).empty()) bad("'" + model.joint_name[c.r2] + "' must end the coupler");
    couplers.push_back(c);
  }
  if (couplers.size() != 2) bad("the platform must carry exactly two couplers besides the U");

  std::vector<int> cranks;
  for (int b : moduleChildren(t.base)) {
    if (b == t.u1) continue;
    if (!revolute(b)) bad("'" + model.joint_name[b] + "' on the base must be revolute (crank or actuator pivot)");
    if (moduleChildren(b).empty()) cranks.push_back(b);
  }
  if (cranks.size() != 2) bad("the base link must carry exactly two cranks (revolutes with no child joint)");

  std::array<bool, 2> crank_used{false, false};
  std::array<bool, 2> coupler_used{false, false};
  for (int i = 0; i < 2; ++i) {
    SideRoles& s = t.sides[i];
    s.act = model.jointIndex(spec.active[i]);
    s.pivot = model.parent[s.act];
    if (model.joint_type[s.act] != JointType::Prismatic || !moduleChildren(s.act).empty()) {
      bad("active joint '" + spec.active[i] + "' must be a prismatic rod ending its chain");
    }
    if (s.pivot <= 0 || model.parent[s.pivot] != t.base || !revolute(s.pivot) || moduleChildren(s.pivot).size() != 1) {
      bad("the rod '" + spec.active[i] + "' must hang from a revolute pivot on the base link");
    }
    // The crank and the coupler of this side are the ones whose points are nearest the rod end.
    const Vector3& m0 = data0.oMi[s.act].p;
    const auto nearest = [&](const auto& point_of, std::array<bool, 2>& used) {
      const int pick = (point_of(0) - m0).norm() <= (point_of(1) - m0).norm() ? 0 : 1;
      if (used[pick]) bad("the two rods end at the same crank or coupler");
      used[pick] = true;
      return pick;
    };
    const int ic = nearest([&](int k) { return Vector3(data0.oMi[cranks[k]].p); }, crank_used);
    const int ik = nearest([&](int k) { return Vector3(data0.oMi[couplers[k].r2].p); }, coupler_used);
    s.crank = cranks[ic];
    s.e1 = couplers[ik].e1;
    s.e2 = couplers[ik].e2;
    s.r1 = couplers[ik].r1;
    s.r2 = couplers[ik].r2;
  }
  return t;
}

// Two unit vectors spanning the plane normal to the unit vector n.
std::pair<Vector3, Vector3> planeBasis(const Vector3& n) {
  const Vector3 t =
      (n.cross(Vector3::UnitX()).norm() > 0.5 ? n.cross(Vector3::UnitX()) : n.cross(Vector3::UnitY())).normalized();
  return {t, n.cross(t)};
}

Vector3 cutAxisInR2(const Model& model, const SideRoles& r) {
  return (model.joint_placement[r.r2].R.transpose() * model.axis[r.r1]).cross(model.axis[r.r2]);
}

}  // namespace

// The platform (link of U₂) in the base frame and the unit twists of U₁ and U₂.
struct Surrpr2u1Module::Pose {
  Matrix3 R;
  Vector3 p;
  Motion xi1, xi2;
};

// One side for a platform pose (base frame).
struct Surrpr2u1Module::SideState {
  Eigen::PartialPivLU<Matrix6> lu6;  // coupler loop: [ξE1 ξE2 ξR1 ξR2 −ξC −ξF]
  Eigen::PartialPivLU<Matrix3> lu3;  // lambda loop: [ξA at m, rod axis, n]
  Motion xiE1, xiE2, xiR1, xiR2, xiC, xiF, xiA, xiD;
  Vector3 e, k, m;
  // NaN until solved: the branch choice at load never picks an unsolved branch.
  double theta = kNaN, alpha = kNaN, stroke = kNaN, length = kNaN;
  double e1 = kNaN, e2 = kNaN, r1 = kNaN, r2 = kNaN;
};

Surrpr2u1Module::Pose Surrpr2u1Module::platformPose(const Vector2& y) const {
  Pose P;
  const Matrix3 R1 = X_u1_.R * rotation(a_u1_, y[y_u1_]);
  const Matrix3 R2j = R1 * X_u2_.R;
  const Vector3 p2 = X_u1_.p + R1 * X_u2_.p;
  P.R = R2j * rotation(a_u2_, y[y_u2_]);
  P.p = p2;
  P.xi1 = revoluteTwist(X_u1_.R * a_u1_, X_u1_.p);
  P.xi2 = revoluteTwist(R2j * a_u2_, p2);
  return P;
}

const char* Surrpr2u1Module::solveSide(const Side& sd, const Pose& P, SideState& st) const {
  const double tiny = kCollapseTolerance * length_scale_;
  // The coupler end k: on the crank's circle and on the sphere of radius l about e.
  st.e = P.R * sd.e0 + P.p;
  const Vector3 d = st.e - sd.k_cp;
  const Vector3 kv = sd.n.cross(sd.k_u);
  const double A = sd.k_u.dot(d);
  const double B = kv.dot(d);
  const double C = (sd.k_r * sd.k_r + d.squaredNorm() - sd.l * sd.l) / (2.0 * sd.k_r);
  const double rho = std::hypot(A, B);
  if (!(rho > tiny) || !(std::abs(C) <= rho)) return "the coupler cannot reach the crank";
  st.theta = std::remainder(std::atan2(B, A) + sd.crank_branch * std::acos(C / rho), 2.0 * M_PI);
  const double ct = std::cos(st.theta);
  const double sn = std::sin(st.theta);
  st.k = sd.k_cp + sd.k_r * (ct * sd.k_u + sn * kv);
  const Matrix3 R_c = rotation(sd.n, st.theta);
  st.m = sd.c + R_c * (sd.m0 - sd.c);

  // The lambda loop in the plane normal to the pivot axis.
  const Vector3 ml = sd.R_act.transpose() * (st.m - sd.b);
  const auto planar = [&](const Vector3& x) { return Vector3(x - sd.a_act * sd.a_act.dot(x)); };
  const Vector3 po = planar(sd.o);
  const Vector3 pa = planar(sd.a);
  const Vector3 pm = planar(ml);
  const double aa = pa.squaredNorm();
  const double ao = po.dot(pa);
  const double disc = ao * ao - aa * (po.squaredNorm() - pm.squaredNorm());
  if (!(disc > tiny * tiny)) return "the rod cannot reach the crank (below its minimum length)";
  st.stroke = (-ao + sd.stroke_sign * std::sqrt(disc)) / aa;
  st.alpha = angleAbout(sd.a_act, sd.o + st.stroke * sd.a, ml);
  st.length = pm.norm();

  // The coupler's platform U points the rod at k, its rod-end U the R2 link's f along the crank's f.
  const Matrix3 R_e1 = P.R * sd.R_e1;
  if (!pointAlong(sd.a_e1, sd.R_e12 * sd.a_e2, sd.R_e12 * sd.rod, R_e1.transpose() * (st.k - st.e), sd.e_branch, st.e1,
                  st.e2)) {
    return "the coupler's platform U cannot point the rod at the crank";
  }
  const Matrix3 R_e1l = R_e1 * rotation(sd.a_e1, st.e1);
  const Matrix3 R_e2 = R_e1l * sd.R_e12 * rotation(sd.a_e2, st.e2);
  const Vector3 F = sd.R_crank * rotation(sd.a_crank, st.theta) * sd.f1;
  const Matrix3 R_r1 = R_e2 * sd.R_r1;
  if (!pointAlong(sd.a_r1, sd.R_r12 * sd.a_r2, sd.R_r12 * sd.f2, R_r1.transpose() * F, sd.r_branch, st.r1, st.r2)) {
    return "the coupler's rod-end U cannot follow the crank";
  }
  st.xiE1 = revoluteTwist(R_e1 * sd.a_e1, st.e);
  st.xiE2 = revoluteTwist(R_e1l * sd.R_e12 * sd.a_e2, st.e);
  st.xiR1 = revoluteTwist(R_r1 * sd.a_r1, st.k);
  st.xiR2 = revoluteTwist(R_r1 * rotation(sd.a_r1, st.r1) * sd.R_r12 * sd.a_r2, st.k);
  st.xiC = revoluteTwist(sd.n, sd.c);
  st.xiF = revoluteTwist(F, st.k);
  const Vector3 nA = sd.R_act * sd.a_act;
  st.xiA = revoluteTwist(nA, sd.b);
  st.xiD = Motion(Vector3::Zero(), sd.R_act * rotation(sd.a_act, st.alpha) * sd.a);

  Matrix6 M;
  M << st.xiE1.toVector(), st.xiE2.toVector(), st.xiR1.toVector(), st.xiR2.toVector(), -st.xiC.toVector(),
      -st.xiF.toVector();
  st.lu6.compute(M);
  if (!(st.lu6.rcond() > kSingularRcond)) return "the coupler loop is singular (crank, rod and U joints aligned)";
  Matrix3 J;
  J << pointVelocity(st.xiA, st.m), st.xiD.v, nA;
  st.lu3.compute(J);
  if (!(std::abs(st.lu3.determinant()) > kCollapseTolerance * length_scale_)) {
    return "the rod is aligned with the crank (singular lambda loop)";
  }
  return nullptr;
}

// x = (Ė1, Ė2, Ṙ1, Ṙ2, θ̇, α̇, ḋ) for the platform twist V; with `A` (the platform's acceleration at
// ÿ = 0) the accelerations at ÿ = 0 instead (then V is the platform twist at ẏ).
void Surrpr2u1Module::sideRates(const SideState& st, const Motion& V, const Motion* A, Vector7& x) {
  const Vector6 v6 = st.lu6.solve(-V.toVector());
  const double theta_d = v6[4];
  const Vector3 vm = theta_d * pointVelocity(st.xiC, st.m);
  const Vector3 v3 = st.lu3.solve(vm);
  if (!A) {
    x << v6.head<5>(), v3[0], v3[1];
    return;
  }
  // Coupler: the R2 link's acceleration along the platform chain equals the crank's, plus the cut.
  const Motion V1 = V + v6[0] * st.xiE1;
  const Motion V2 = V1 + v6[1] * st.xiE2;
  const Motion V3 = V2 + v6[2] * st.xiR1;
  const Motion bias = v6[0] * V.cross(st.xiE1) + v6[1] * V1.cross(st.xiE2) + v6[2] * V2.cross(st.xiR1) +
                      v6[3] * V3.cross(st.xiR2) - (v6[5] * theta_d) * st.xiC.cross(st.xiF);
  const Vector6 a6 = st.lu6.solve(-(A->toVector() + bias.toVector()));
  // Lambda: the rod end's acceleration equals the crank point's.
  const Motion Vc = theta_d * st.xiC;
  const Motion Va = v3[0] * st.xiA + v3[1] * st.xiD;
  const Motion bias_a = (v3[1] * v3[0]) * st.xiA.cross(st.xiD);
  const Vector3 rhs = pointAcceleration(a6[4] * st.xiC, Vc, st.m) - pointAcceleration(bias_a, Va, st.m);
  const Vector3 a3 = st.lu3.solve(rhs);
  x << a6.head<5>(), a3[0], a3[1];
}

const char* Surrpr2u1Module::evaluateActuators(const Vector2& y, Vector2& u, Matrix2* A) const {
  if (!y.allFinite()) return "y is not finite";
  const Pose P = platformPose(y);
  for (int i = 0; i < 2; ++i) {
    SideState st;
    if (const char* why = solveSide(sides_[i], P, st)) return why;
    u[i] = st.stroke;
    if (!A) continue;
    for (int j = 0; j < 2; ++j) {
      Vector7 x;
      sideRates(st, j == y_u1_ ? P.xi1 : P.xi2, nullptr, x);
      (*A)(i, j) = x[6];
    }
  }
  return nullptr;
}

void Surrpr2u1Module::fail(const std::string& reason) const {
  throw NumericalError(source_.empty() ? spec().file_path : source_, moduleLabel(spec()), reason);
}

Vector2 Surrpr2u1Module::actuated(const Vector2& y) const {
  Vector2 u;
  if (const char* why = evaluateActuators(y, u, nullptr)) {
    fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
  }
  return u;
}

Vector2 Surrpr2u1Module::rodLengths(const Vector2& y) const {
  if (!y.allFinite()) fail("y is not finite");
  const Pose P = platformPose(y);
  Vector2 d;
  for (int i = 0; i < 2; ++i) {
    SideState st;
    if (const char* why = solveSide(sides_[i], P, st)) {
      fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
    }
    d[i] = st.length;
  }
  return d;
}

Matrix2 Surrpr2u1Module::actuatorJacobian(const Vector2& y) const {
  Vector2 u;
  Matrix2 A;
  if (const char* why = evaluateActuators(y, u, &A)) {
    fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
  }
  return A;
}

// NOLINTNEXTLINE(readability-function-cognitive-complexity)
Surrpr2u1Module::Surrpr2u1Module(const ModuleSpec& spec, const std::string& source_file,
                                 const Surrpr2u1Options& options)
    : Submechanism(spec, kJoints, kJoints, 2, 2, 4,
                   [&] {
                     std::vector<int> idx;
                     for (const std::string& a : spec.active) idx.push_back(indexOf(spec.spanning_tree, a));
                     return idx;
                   }()),
      source_(source_file),
      options_(options) {
  const std::string who = moduleLabel(spec);
  const std::string& file = spec.file_path;
  if (file.empty()) throw ModelError(source_file, who, "a 2-SU[RRPR]+1U module needs a file_path to its URDF");
  const Model model = loadUrdf(file);
  // Topology first (it names the base); then the geometry relative to the base link.
  Data data(model);
  forwardKinematics(model, data, model.neutral());
  const Topology topo = findTopology(model, data, spec, source_file);
  const SE3 base_inv = data.oMi[topo.base].inverse();
  for (SE3& T : data.oMi) T = base_inv * T;
  const auto misfit = [&](const std::string& reason) { throw NotClosedForm(file, who, reason); };
  const auto coord = [&](int body) { return indexOf(spec.spanning_tree, model.joint_name[body]); };

  y_u1_ = topo.u1 == model.jointIndex(spec.independent[0]) ? 0 : 1;
  y_u2_ = 1 - y_u1_;
  i_u1_ = coord(topo.u1);
  i_u2_ = coord(topo.u2);
  X_u1_ = model.joint_placement[topo.u1];
  X_u2_ = model.joint_placement[topo.u2];
  a_u1_ = model.axis[topo.u1];
  a_u2_ = model.axis[topo.u2];
  base_link_ = model.body_name[topo.base];
  platform_link_ = model.body_name[topo.u2];
  if ((X_u1_.R * a_u1_).cross(X_u1_.R * X_u2_.R * a_u2_).norm() < 1e-6) {
    throw ModelError(file, who, "the two U axes are parallel; not a 2-SU[RRPR]+1U");
  }
  length_scale_ = 0.0;
  for (const SideRoles& r : topo.sides) {
    length_scale_ = std::max(length_scale_, (data.oMi[r.act].p - data.oMi[r.pivot].p).norm());
  }
  if (!(length_scale_ > 0.0)) throw ModelError(file, who, "the rods have zero length at q = 0");
  const double tiny = kCollapseTolerance * length_scale_;

  for (int i = 0; i < 2; ++i) {
    const SideRoles& r = topo.sides[i];
    Side& sd = sides_[i];
    sd.iC = coord(r.crank);
    sd.iA = coord(r.pivot);
    sd.iAct = coord(r.act);
    sd.iE1 = coord(r.e1);
    sd.iE2 = coord(r.e2);
    sd.iR1 = coord(r.r1);
    sd.iR2 = coord(r.r2);
    const SE3& Xc = model.joint_placement[r.crank];
    sd.c = Xc.p;
    sd.R_crank = Xc.R;
    sd.a_crank = model.axis[r.crank];
    sd.n = (Xc.R * sd.a_crank).normalized();
    const SE3& Xa = model.joint_placement[r.pivot];
    sd.b = Xa.p;
    sd.R_act = Xa.R;
    sd.a_act = model.axis[r.pivot];
    if ((Xa.R * sd.a_act).cross(sd.n).norm() > 1e-6) {
      misfit("the pivot '" + model.joint_name[r.pivot] + "' is not parallel to the crank '" +
             model.joint_name[r.crank] + "' (the lambda loop is not planar)");
    }
    sd.o = model.joint_placement[r.act].p;
    sd.a = model.joint_placement[r.act].R * model.axis[r.act];
    sd.m0 = data.oMi[r.act].p;
    const Vector3 k0 = data.oMi[r.r2].p;
    sd.k_cp = sd.c + sd.n * sd.n.dot(k0 - sd.c);
    sd.k_r = (k0 - sd.k_cp).norm();
    if (!(sd.k_r > tiny)) misfit("the coupler end lies on the crank axis '" + model.joint_name[r.crank] + "'");
    sd.k_u = (k0 - sd.k_cp) / sd.k_r;
    const SE3& Xe1 = model.joint_placement[r.e1];
    sd.e0 = Xe1.p;
    sd.R_e1 = Xe1.R;
    sd.a_e1 = model.axis[r.e1];
    sd.R_e12 = model.joint_placement[r.e2].R;
    sd.a_e2 = model.axis[r.e2];
    sd.rod = model.joint_placement[r.r1].p;
    sd.R_r1 = model.joint_placement[r.r1].R;
    sd.a_r1 = model.axis[r.r1];
    sd.R_r12 = model.joint_placement[r.r2].R;
    sd.a_r2 = model.axis[r.r2];
    sd.l = sd.rod.norm();
    if (model.joint_placement[r.e2].p.norm() > tiny || model.joint_placement[r.r2].p.norm() > tiny) {
      misfit("the coupler's U joints ('" + model.joint_name[r.e1] + "', '" + model.joint_name[r.e2] + "'; '" +
             model.joint_name[r.r1] + "', '" + model.joint_name[r.r2] + "') do not share their origins");
    }
    if (sd.a_e1.cross(sd.R_e12 * sd.a_e2).norm() < 1e-6 || sd.a_r1.cross(sd.R_r12 * sd.a_r2).norm() < 1e-6) {
      misfit("a U joint of the coupler has parallel axes");
    }
    // The rod-end U and the cut revolute about f form the spherical joint at k.
    sd.f2 = cutAxisInR2(model, r).normalized();
    sd.f1 = data.oMi[r.crank].R.transpose() * data.oMi[r.r2].R * sd.f2;
    const Vector3 po = sd.o - sd.a_act * sd.a_act.dot(sd.o);
    const Vector3 pa = sd.a - sd.a_act * sd.a_act.dot(sd.a);
    const double ao = po.dot(pa);
    if (std::abs(ao) < 0.5 * po.norm() * pa.norm()) {
      misfit("the rod '" + spec.active[i] + "' does not point away from its pivot");
    }
    sd.stroke_sign = ao > 0.0 ? 1.0 : -1.0;
  }

  // The branches that hold q = 0: try both of each choice in order (crank, platform U, rod-end U).
  const Pose P0 = platformPose(Vector2::Zero());
  for (int i = 0; i < 2; ++i) {
    Side& sd = sides_[i];
    const auto score = [&](const SideState& st, int stage) {
      if (stage == 0) return std::abs(st.theta);
      if (stage == 1) return std::abs(st.e1) + std::abs(st.e2);
      return std::abs(st.r1) + std::abs(st.r2);
    };
    std::array<double*, 3> branch{&sd.crank_branch, &sd.e_branch, &sd.r_branch};
    for (int stage = 0; stage < 3; ++stage) {
      double best = std::numeric_limits<double>::infinity();
      double pick = 1.0;
      for (double b : {1.0, -1.0}) {
        *branch[stage] = b;
        SideState st;
        solveSide(sd, P0, st);  // a later stage may fail on a wrong default branch; unset angles stay NaN
        const double sc = score(st, stage);
        if (sc < best) {
          best = sc;
          pick = b;
        }
      }
      *branch[stage] = pick;
    }
  }

  ModuleState s0 = Submechanism::createState();
  const Vector2 zero = Vector2::Zero();
  try {
    closeAt(zero, zero, s0);
  } catch (const NumericalError& e) {
    misfit(std::string("y = 0 is outside the workspace: ") + e.reason());
  }
  if (s0.q.cwiseAbs().maxCoeff() > 1e-9) {
    misfit("the closed form does not reproduce q = 0 at y = 0 (off by " + str(s0.q.cwiseAbs().maxCoeff()) +
           "): is the URDF assembled at q = 0?");
  }
  const Eigen::JacobiSVD<Matrix2> svd(Matrix2(s0.Gu));
  if (!(svd.singularValues()[1] > 1e-6 * svd.singularValues()[0])) {
    throw ModelError(file, who,
                     "the rods do not determine the platform at q = 0 (singular actuator Jacobian); not a "
                     "2-SU[RRPR]+1U");
  }
}

ModuleState Surrpr2u1Module::createState() const {
  ModuleState s = Submechanism::createState();
  const Vector2 zero = Vector2::Zero();
  closeAt(zero, zero, s);
  return s;
}

void Surrpr2u1Module::closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const {
  if (y.size() != 2 || yd.size() != 2) fail("closure needs y and ẏ of size 2");
  const Vector2 y2 = y;
  const Vector2 yd2 = yd;
  closeAt(y2, yd2, s);
}

void Surrpr2u1Module::closeAt(const Vector2& y, const Vector2& yd, ModuleState& s) const {
  if (!y.allFinite() || !yd.allFinite()) fail("y or ẏ is not finite");
  const Pose P = platformPose(y);
  const Motion V_P = yd[y_u1_] * P.xi1 + yd[y_u2_] * P.xi2;
  // The platform's acceleration at ÿ = 0: the U₂ screw turns with the U₁ link.
  const Motion A_P = (yd[y_u1_] * yd[y_u2_]) * P.xi1.cross(P.xi2);

  VectorQ q = VectorQ::Zero();
  VectorQ g = VectorQ::Zero();
  MatrixG G = MatrixG::Zero();
  q[i_u1_] = y[y_u1_];
  q[i_u2_] = y[y_u2_];
  G(i_u1_, y_u1_) = 1.0;
  G(i_u2_, y_u2_) = 1.0;

  for (const Side& sd : sides_) {
    SideState st;
    if (const char* why = solveSide(sd, P, st)) {
      fail("y = (" + str(y[0]) + ", " + str(y[1]) + ") rad is outside the workspace: " + why);
    }
    const std::array<int, 7> idx{sd.iE1, sd.iE2, sd.iR1, sd.iR2, sd.iC, sd.iA, sd.iAct};
    const std::array<double, 7> val{st.e1, st.e2, st.r1, st.r2, st.theta, st.alpha, st.stroke};
    Vector7 x;
    for (int j = 0; j < 2; ++j) {
      sideRates(st, j == y_u1_ ? P.xi1 : P.xi2, nullptr, x);
      for (int k = 0; k < 7; ++k) G(idx[k], j) = x[k];
    }
    sideRates(st, V_P, &A_P, x);
    for (int k = 0; k < 7; ++k) {
      q[idx[k]] = val[k];
      g[idx[k]] = x[k];
    }
  }

  s.y = y;
  s.q = q;
  s.G = G;
  s.g = g;
  updateActuatorJacobian(s);
}

void Surrpr2u1Module::independentFromActuated(ConstVectorRef u, ModuleState& s) const {
  if (u.size() != 2) fail("independentFromActuated needs u of size 2");
  const Vector2 u2 = u;
  if (!u2.allFinite()) fail("actuator values u are not finite");
  Vector2 y = s.y.size() == 2 && s.y.allFinite() ? Vector2(s.y) : Vector2::Zero();
  if (const char* why = detail::dampedNewton2(
          [this](const Vector2& yy, Vector2& uu, Matrix2* A) { return evaluateActuators(yy, uu, A); }, u2, y,
          options_.max_iterations, options_.tolerance, kCollapseTolerance)) {
    fail("actuator values u = (" + str(u2[0]) + ", " + str(u2[1]) + ") m: " + why);
  }
  const Vector2 zero = Vector2::Zero();
  closeAt(y, zero, s);
}

std::vector<Vector2> Surrpr2u1Module::forwardSolutions(const Vector2& u) const {
  const auto evaluate = [this](const Vector2& yy, Vector2& uu, Matrix2* A) { return evaluateActuators(yy, uu, A); };
  // Coarse seeds need more steps than the warm-started forward map.
  return detail::rootsOnTorus(
      [&](Vector2& y) { return detail::dampedNewton2(evaluate, u, y, 60, options_.tolerance, kCollapseTolerance); },
      options_.seed_grid);
}

std::vector<VectorX> Surrpr2u1Module::assemblyModes(ConstVectorRef u) const {
  if (u.size() != 2 || !u.allFinite()) fail("assemblyModes needs 2 finite actuator values");
  std::vector<VectorX> out;
  for (const Vector2& y : forwardSolutions(u)) out.emplace_back(y);
  return out;
}

ModuleSpec surrpr2u1NumericalSpec(const ModuleSpec& spec, const std::string& source_file) {
  const Model model = loadUrdf(spec.file_path);
  Data data(model);
  forwardKinematics(model, data, model.neutral());
  const Topology t = findTopology(model, data, spec, source_file);
  ModuleSpec num = spec;
  num.type = "NUMERICAL";
  num.loop_constraints.clear();
  for (const SideRoles& r : t.sides) {
    const Vector3 n = data.oMi[r.crank].R * model.axis[r.crank];
    const auto [t1, t2] = planeBasis((data.oMi[r.act].R.transpose() * n).normalized());
    LoopConstraintSpec rod;
    rod.cut_joint = model.joint_name[r.act] + "_rod_end";
    rod.predecessor_body = model.body_name[r.act];
    rod.successor_body = model.body_name[r.crank];
    for (const Vector3& tv : {t1, t2}) {
      ConstraintAxis ax;
      ax.name = "in-plane translation";
      ax.axis.tail<3>() = tv;
      rod.axes.push_back(ax);
    }
    LoopConstraintSpec end;
    end.cut_joint = model.joint_name[r.r2] + "_crank";
    end.predecessor_body = model.body_name[r.r2];
    end.successor_body = model.body_name[r.crank];
    for (int k = 0; k < 3; ++k) {
      ConstraintAxis ax;
      ax.name = std::string("translation ") + "xyz"[k];
      ax.axis[3 + k] = 1.0;
      end.axes.push_back(ax);
    }
    // A revolute cut about f = c₁ × c₂ (NumericalModule's convention): c₁, c₂ are the rod-end U axes.
    // The U axes may be orthogonal only to the URDF's rounding; the constrained rotations must be
    // exactly orthogonal (their cross product, the cut axis, is the same).
    const Vector3 w2 = model.axis[r.r2].normalized();
    const Vector3 w1 = model.joint_placement[r.r2].R.transpose() * model.axis[r.r1];
    ConstraintAxis c1;
    ConstraintAxis c2;
    c1.name = "rotation about the rod-end U's first axis";
    c1.axis.head<3>() = (w1 - w2 * w2.dot(w1)).normalized();
    c2.name = "rotation about the rod-end U's second axis";
    c2.axis.head<3>() = w2;
    end.axes.push_back(c1);
    end.axes.push_back(c2);
    num.loop_constraints.push_back(rod);
    num.loop_constraints.push_back(end);
  }
  return num;
}

SubmechanismPtr createSurrpr2u1Module(const ModuleSpec& spec, const std::string& source_file) {
  try {
    return std::make_shared<Surrpr2u1Module>(spec, source_file);
  } catch (const Surrpr2u1Module::NotClosedForm& e) {
    const ModuleSpec num = surrpr2u1NumericalSpec(spec, source_file);
    const Model model = loadUrdf(spec.file_path);
    const bool is_tree = model.nv > static_cast<int>(spec.spanning_tree.size());
    ModuleSpec on = num;
    std::string tree_file;
    if (is_tree) {
      tree_file = spec.file_path;
      on.file_path.clear();
    }
    auto mod = std::make_shared<NumericalModule>(on, source_file, tree_file);
    mod->addNote(moduleLabel(spec) + ": " + e.reason() +
                 "; closed numerically with revolute cut joints at the rod ends and the coupler ends instead");
    return mod;
  }
}

}  // namespace spindle
