#include "spindle/submechanisms/active_ankle.hpp"

#include "module_geometry.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "spindle/algorithms/kinematics.hpp"
#include "spindle/io/urdf.hpp"

namespace spindle {

namespace {

using detail::indexOf;
using detail::moduleLabel;
using detail::pointAlong;
using detail::rotation;
using detail::str;

using Matrix63 = Eigen::Matrix<double, 6, 3>;
using Matrix2 = Eigen::Matrix2d;
using Vector2 = Eigen::Vector2d;

constexpr int kJoints = 21;
constexpr double kLimitSlack = 1e-9;  // [rad, m]: a joint at its limit within rounding is inside  // 3 cranks, the
                                      // platform's 6-joint chain, 2 U revolutes per rod

// The module's solver workspace: the last platform pose, the warm start of Newton's method.
struct ActiveAnkleWorkspace final : ModuleWorkspace {
  AnklePose pose;
};

std::string triple(const Vector3& v) { return "(" + str(v[0]) + ", " + str(v[1]) + ", " + str(v[2]) + ")"; }

// XYZ Euler angles of M = Rx(α) Ry(β) Rz(γ), |β| < π/2.
Vector3 eulerXyz(const Matrix3& M) {
  return {std::atan2(-M(1, 2), M(2, 2)), std::asin(std::clamp(M(0, 2), -1.0, 1.0)), std::atan2(-M(0, 1), M(0, 0))};
}

// The rates of a U joint: ḃ₁ (w₁ × ρ) + ḃ₂ (w₂ × ρ) = Δv, consistent since Δv ⊥ ρ; solved by its
// normal equations (2×2).
Vector2 uRates(const Matrix2& N_inv, const Vector3& n1, const Vector3& n2, const Vector3& dv) {
  return N_inv * Vector2(n1.dot(dv), n2.dot(dv));
}

}  // namespace

// Everything closure() needs at one configuration (base frame).
struct ActiveAnkleModule::Kinematics {
  Vector3 s, theta;                    // chain: prismatic and revolute coordinates
  Matrix3 W_inv;                       // ω = W θ̇
  std::array<Vector3, 3> w_chain;      // chain revolute axes
  Eigen::PartialPivLU<Matrix6> lu;     // of J_x
  Matrix63 X;                          // (ω, ė) = X q̇
  std::array<Vector2, 6> b;            // U angles
  std::array<Vector3, 6> w1, w2, rho;  // U axes, rod vector e_i − c_i
  std::array<Matrix2, 6> N_inv;        // U normal equations
  std::array<Vector3, 6> ee;           // EE points e_i
  std::array<Vector3, 6> n1, n2;       // w₁ × ρ, w₂ × ρ
  AnklePose pose;
};

void ActiveAnkleModule::fail(const std::string& reason) const {
  throw NumericalError(source_.empty() ? spec().file_path : source_, moduleLabel(spec()), reason);
}

// Reads the geometry from the URDF with a named ModelError for each way it can fail to be a
// 3-R[2-SS]: a long, linear sequence of checks, which split up would only scatter.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
ActiveAnkleModule::ActiveAnkleModule(const ModuleSpec& spec, const std::string& source_file)
    : Submechanism(spec, kJoints, kJoints, 3, 3, 5,
                   [&] {
                     std::vector<int> idx;
                     for (const std::string& a : spec.active) idx.push_back(indexOf(spec.spanning_tree, a));
                     return idx;
                   }()),
      source_(source_file) {
  const std::string who = moduleLabel(spec);
  const std::string& file = spec.file_path;
  const auto count = [](const std::vector<std::string>& v) { return std::to_string(v.size()); };
  if (file.empty()) throw ModelError(source_file, who, "a 3-R[2-SS] module needs a file_path to its URDF");
  if (spec.spanning_tree.size() != kJoints) {
    throw ModelError(source_file, who,
                     "a 3-R[2-SS] module has 21 spanning-tree joints (3 cranks, the platform's 3 prismatic and 3 "
                     "revolute joints, 2 U revolutes per rod), not " +
                         count(spec.spanning_tree));
  }
  if (spec.active.size() != 3 || spec.independent != spec.active) {
    throw ModelError(source_file, who,
                     "a 3-R[2-SS] module has the three cranks as its active and independent joints, in the same order");
  }
  detail::requireJointsInSpanningTree(spec, source_file, who);

  const Model model = loadUrdf(file);
  const auto bad = [&](const std::string& reason) { throw ModelError(file, who, reason + "; not a 3-R[2-SS]"); };
  for (const std::string& j : spec.spanning_tree) {
    if (std::none_of(model.joint_name.begin(), model.joint_name.end(), [&](const std::string& n) { return n == j; })) {
      bad("joint '" + j + "' is not in the URDF");
    }
  }
  const auto coord = [&](int body) { return body <= 0 ? -1 : indexOf(spec.spanning_tree, model.joint_name[body]); };
  const auto is = [&](int body, JointType t) { return model.joint_type[body] == t; };
  const auto moduleChildren = [&](int body) {
    std::vector<int> out;
    for (int k : model.children[body]) {
      if (coord(k) >= 0) out.push_back(k);
    }
    return out;
  };

  Data data(model);
  forwardKinematics(model, data, model.neutral());
  const int base = model.parent[model.jointIndex(spec.active[0])];
  const SE3 base_inv = data.oMi[base].inverse();
  for (SE3& T : data.oMi) T = base_inv * T;
  base_link_ = model.body_name[base];

  // The platform's chain: the module joint on the base that is not a crank.
  std::vector<int> chain;
  for (int b : moduleChildren(base)) {
    if (indexOf(spec.active, model.joint_name[b]) < 0) chain.push_back(b);
  }
  if (chain.size() != 1) bad("the base link '" + base_link_ + "' must carry the three cranks and the platform's chain");
  for (int k = 0; k < 5; ++k) {
    const std::vector<int> next = moduleChildren(chain.back());
    if (next.size() != 1) bad("'" + model.joint_name[chain.back()] + "' must carry exactly one joint of the chain");
    chain.push_back(next[0]);
  }
  const int platform = chain.back();
  if (!moduleChildren(platform).empty()) bad("the platform hangs at the end of the chain and carries no joint");
  platform_link_ = model.body_name[platform];
  Matrix3 P;
  for (int k = 0; k < 6; ++k) {
    const int j = chain[k];
    chain_i_[k] = coord(j);
    if (!is(j, k < 3 ? JointType::Prismatic : JointType::Revolute)) {
      bad("the platform's chain is three prismatic joints, then three revolutes; '" + model.joint_name[j] + "' is not");
    }
    if (k < 3) P.col(k) = data.oMi[j].R * model.axis[j];
    if (k >= 3) A_.col(k - 3) = model.axis[j];
    if (k >= 3 && model.joint_placement[j].p.norm() > 1e-12) {
      bad("the chain's revolutes must share their origin; '" + model.joint_name[j] + "' is offset");
    }
    if (k >= 4 && (model.joint_placement[j].R - Matrix3::Identity()).norm() > 1e-12) {
      bad("the chain's last two revolutes must not rotate their frames ('" + model.joint_name[j] + "')");
    }
  }
  if (std::abs(P.determinant()) < 1e-9) bad("the chain's prismatic axes are not independent");
  if ((A_.transpose() * A_ - Matrix3::Identity()).norm() > 1e-9 || A_.determinant() < 0.0) {
    bad("the chain's revolute axes must be orthonormal and right-handed");
  }
  P_inv_ = P.inverse();
  R_A_ = data.oMi[chain[3]].R;
  origin0_ = data.oMi[platform].p;
  const SE3 platform_inv = data.oMi[platform].inverse();
  geometry_.reference_origin = origin0_;

  // The legs.
  scale_ = 0.0;
  for (int k = 0; k < 3; ++k) {
    const int crank = model.jointIndex(spec.active[k]);
    if (!is(crank, JointType::Revolute) || model.parent[crank] != base) {
      bad("crank '" + spec.active[k] + "' must be a revolute on the base link '" + base_link_ + "'");
    }
    crank_i_[k] = coord(crank);
    crank_R_[k] = model.joint_placement[crank].R;
    crank_a_[k] = model.axis[crank];
    geometry_.centre[k] = data.oMi[crank].p;
    geometry_.axis[k] = data.oMi[crank].R * model.axis[crank];
    const std::vector<int> u1s = moduleChildren(crank);
    if (u1s.size() != 2) bad("crank '" + spec.active[k] + "' must carry two rods");
    for (int s = 0; s < 2; ++s) {
      const int u1 = u1s[s];
      const std::vector<int> u2s = moduleChildren(u1);
      if (!is(u1, JointType::Revolute) || u2s.size() != 1 || !is(u2s[0], JointType::Revolute) ||
          !moduleChildren(u2s[0]).empty()) {
        bad("rod joint '" + model.joint_name[u1] + "' must be the first of two revolutes (a U) ending the rod");
      }
      const int u2 = u2s[0];
      if (model.joint_placement[u2].p.norm() > 1e-12) {
        bad("'" + model.joint_name[u1] + "' and '" + model.joint_name[u2] + "' do not share their origin (no U)");
      }
      const int i = 2 * k + s;
      Rod& rod = rods_[i];
      rod.i1 = coord(u1);
      rod.i2 = coord(u2);
      rod.R1 = model.joint_placement[u1].R;
      rod.a1 = model.axis[u1];
      rod.R12 = model.joint_placement[u2].R;
      rod.a2 = model.axis[u2];
      if (rod.a1.cross(rod.R12 * rod.a2).norm() < 1e-6) {
        bad("the U of '" + model.joint_name[u1] + "' has parallel axes");
      }
      // The rod end: the one frame fixed to the rod link besides the link itself.
      int end = -1;
      for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
        if (model.frames[f].body == u2 && model.frames[f].name != model.body_name[u2]) {
          if (end >= 0) {
            bad("the rod link '" + model.body_name[u2] + "' carries more than one frame (which is its end?)");
          }
          end = f;
        }
      }
      if (end < 0) bad("the rod link '" + model.body_name[u2] + "' has no rod-end frame (a link on a fixed joint)");
      rod.f = model.frames[end].placement.p;
      const Vector3 end_world = data.oMi[u2].act(rod.f);
      geometry_.crank_point[i] = data.oMi[u1].p - geometry_.centre[k];
      geometry_.ee_point[i] = platform_inv.act(end_world);
      geometry_.rod_length[i] = rod.f.norm();
      scale_ = std::max(scale_, rod.f.norm());
      const Vector3 w = rod.a1.cross(rod.R12 * rod.a2);
      const Vector3 l0 = rod.R12 * rod.f;
      const double side = w.dot(l0) / (w.norm() * l0.norm());
      if (std::abs(side) < 1e-6) bad("the U of rod '" + model.joint_name[u1] + "' is singular at q = 0");
      rod.branch = side > 0.0 ? 1.0 : -1.0;
    }
  }
  if (!(scale_ > 0.0)) bad("the rods have zero length");
  for (int c = 0; c < kJoints; ++c) {
    const JointLimits& lim = model.limits[model.jointIndex(spec.spanning_tree[c])];
    const bool given = lim.lower < lim.upper;
    lower_[c] = given ? lim.lower : -std::numeric_limits<double>::infinity();
    upper_[c] = given ? lim.upper : std::numeric_limits<double>::infinity();
  }

  // The reference configuration must close at q = 0.
  ModuleState s0 = Submechanism::createState();
  s0.work = std::make_unique<ActiveAnkleWorkspace>();
  const Vector3 zero = Vector3::Zero();
  AnklePose pose;
  pose.R = R_A_;
  pose.e = origin0_;
  Kinematics kin;
  if (const char* why = solve(zero, pose, kin)) bad(std::string("q = 0 does not close the loops: ") + why);
  write(zero, zero, kin, s0);
  if (s0.q.cwiseAbs().maxCoeff() > 1e-9) {
    bad("the URDF is not assembled at q = 0 (the closure is off by " + str(s0.q.cwiseAbs().maxCoeff()) +
        "): do the rods end on link '" + platform_link_ + "'?");
  }
}

ModuleState ActiveAnkleModule::createState() const {
  ModuleState s = Submechanism::createState();
  auto work = std::make_unique<ActiveAnkleWorkspace>();
  work->pose.R = R_A_;
  work->pose.e = origin0_;
  s.work = std::move(work);
  const Vector3 zero = Vector3::Zero();
  closure(zero, zero, s);
  return s;
}

void ActiveAnkleModule::platformPose(const Vector3& y, AnklePose& pose) const {
  if (const char* why = active_ankle::forwardKinematics(geometry_, y, pose)) {
    fail("y = " + triple(y) + " rad is outside the workspace: " + why);
  }
}

Vector3 ActiveAnkleModule::rotativeInverse(const Matrix3& R, Vector3* e) const {
  RotativeIkResult r;
  const double eps = 1e-22 * scale_ * scale_;
  if (const char* why = active_ankle::rotativeInverseKinematics(geometry_, R, AnkleMode::Normal, eps, 100, r)) {
    fail(std::string("the orientation is out of reach (RIKM): ") + why);
  }
  for (int k = 0; k < 3; ++k) {
    const int c = crank_i_[k];
    if (r.q[k] < lower_[c] - kLimitSlack || r.q[k] > upper_[c] + kLimitSlack) {
      fail("the orientation is out of reach: crank '" + spec().spanning_tree[c] + "' would be at " + str(r.q[k]) +
           ", beyond its URDF limits [" + str(lower_[c]) + ", " + str(upper_[c]) + "]");
    }
  }
  if (e) *e = r.e;
  return r.q;
}

// Pose, chain and U joints at y, and the first-order maps; nullptr or why y is out of reach.
const char* ActiveAnkleModule::solve(const Vector3& y, AnklePose& pose, Kinematics& k) const {
  if (const char* why = active_ankle::forwardKinematics(geometry_, y, pose)) return why;
  k.pose = pose;
  const ActiveAnkleGeometry& g = geometry_;
  Matrix6 Jx;
  Matrix63 Jq;
  active_ankle::rodConstraintJacobians(g, y, pose, Jx, Jq);
  k.lu.compute(Jx);
  k.X = -k.lu.solve(Jq);

  // Chain: translations from e, Euler angles about the chain axes from R_E.
  k.s = P_inv_ * (pose.e - origin0_);
  const Matrix3 M = A_.transpose() * R_A_.transpose() * pose.R * A_;
  const Vector3 th = eulerXyz(M);
  if (std::abs(M(0, 2)) > 1.0 - 1e-9) return "the platform's chain is at its gimbal lock";
  k.theta = th;
  const Matrix3 R1 = R_A_ * rotation(A_.col(0), th[0]);
  k.w_chain = {R_A_ * A_.col(0), R1 * A_.col(1), R1 * rotation(A_.col(1), th[1]) * A_.col(2)};
  Matrix3 W;
  W << k.w_chain[0], k.w_chain[1], k.w_chain[2];
  k.W_inv = W.inverse();

  const std::array<Vector3, 6> c = active_ankle::crankPoints(g, y);
  std::array<Matrix3, 3> Rc;
  for (int leg = 0; leg < 3; ++leg) Rc[leg] = crank_R_[leg] * rotation(crank_a_[leg], y[leg]);
  for (int i = 0; i < 6; ++i) {
    const int leg = i / 2;
    const Rod& rod = rods_[i];
    const Matrix3 Ru1 = Rc[leg] * rod.R1;
    k.ee[i] = active_ankle::eePoint(g, i, pose);
    k.rho[i] = k.ee[i] - c[i];
    if (!pointAlong(rod.a1, rod.R12 * rod.a2, rod.R12 * rod.f, Ru1.transpose() * k.rho[i], rod.branch, k.b[i][0],
                    k.b[i][1])) {
      return "a rod's universal joint cannot point it at its EE point";
    }
    k.w1[i] = Ru1 * rod.a1;
    k.w2[i] = Ru1 * rotation(rod.a1, k.b[i][0]) * rod.R12 * rod.a2;
    const Vector3& n1 = k.n1[i] = k.w1[i].cross(k.rho[i]);
    const Vector3& n2 = k.n2[i] = k.w2[i].cross(k.rho[i]);
    Matrix2 N;
    N << n1.dot(n1), n1.dot(n2), n1.dot(n2), n2.dot(n2);
    const double l2 = scale_ * scale_;
    if (!(N.determinant() > 1e-12 * l2 * l2)) return "a rod's universal joint is singular";
    k.N_inv[i] = N.inverse();
  }
  return nullptr;
}

// The joint rates of the module for crank rates q̇ and platform twist x = (ω, ė) (linear in both).
ActiveAnkleModule::VectorQ ActiveAnkleModule::rates(const Kinematics& k, const Vector3& qd, const Vector6& x) const {
  const Vector3 w = x.head<3>();
  const Vector3 ed = x.tail<3>();
  VectorQ r;
  for (int j = 0; j < 3; ++j) r[crank_i_[j]] = qd[j];
  const Vector3 sd = P_inv_ * ed;
  const Vector3 thd = k.W_inv * w;
  for (int j = 0; j < 3; ++j) {
    r[chain_i_[j]] = sd[j];
    r[chain_i_[3 + j]] = thd[j];
  }
  for (int i = 0; i < 6; ++i) {
    const int leg = i / 2;
    const Vector3 v_e = ed + w.cross(k.ee[i] - k.pose.e);
    const Vector3 dv = v_e - qd[leg] * geometry_.axis[leg].cross(k.ee[i] - geometry_.centre[leg]);
    const Vector2 bd = uRates(k.N_inv[i], k.n1[i], k.n2[i], dv);
    r[rods_[i].i1] = bd[0];
    r[rods_[i].i2] = bd[1];
  }
  return r;
}

// g = Ġ ẏ: the accelerations at ÿ = 0 from the rod constraints differentiated twice.
ActiveAnkleModule::VectorQ ActiveAnkleModule::bias(const Kinematics& k, const Vector3& qd) const {
  const ActiveAnkleGeometry& g = geometry_;
  const Vector6 x = k.X * qd;
  const Vector3 w = x.head<3>();
  const Vector3 ed = x.tail<3>();
  Vector6 phi_bias;
  for (int i = 0; i < 6; ++i) {
    const int leg = i / 2;
    const Vector3 Rp = k.ee[i] - k.pose.e;
    const Vector3 cb = k.ee[i] - k.rho[i] - g.centre[leg];
    const Vector3& a = g.axis[leg];
    const Vector3 rho_d = w.cross(Rp) + ed - qd[leg] * a.cross(cb);
    phi_bias[i] = rho_d.squaredNorm() + k.rho[i].dot(w.cross(w.cross(Rp))) -
                  qd[leg] * qd[leg] * k.rho[i].dot(a.cross(a.cross(cb)));
  }
  const Vector6 xdd = -k.lu.solve(phi_bias);
  const Vector3 al = xdd.head<3>();
  const Vector3 edd = xdd.tail<3>();

  VectorQ r = VectorQ::Zero();
  const Vector3 sdd = P_inv_ * edd;
  const Vector3 thd = k.W_inv * w;
  const Vector3 w1 = thd[0] * k.w_chain[0];
  const Vector3 w12 = w1 + thd[1] * k.w_chain[1];
  const Vector3 chain_bias = w1.cross(thd[1] * k.w_chain[1]) + w12.cross(thd[2] * k.w_chain[2]);
  const Vector3 thdd = k.W_inv * (al - chain_bias);
  for (int j = 0; j < 3; ++j) {
    r[chain_i_[j]] = sdd[j];
    r[chain_i_[3 + j]] = thdd[j];
  }
  for (int i = 0; i < 6; ++i) {
    const int leg = i / 2;
    const Vector3& a = g.axis[leg];
    const Vector3 Rp = k.ee[i] - k.pose.e;
    const Vector3 cb = k.ee[i] - k.rho[i] - g.centre[leg];
    const Vector3 v_e = ed + w.cross(Rp);
    const Vector3 w_c = qd[leg] * a;
    const Vector2 bd = uRates(k.N_inv[i], k.n1[i], k.n2[i], v_e - w_c.cross(k.ee[i] - g.centre[leg]));
    const Vector3 a_e = edd + al.cross(Rp) + w.cross(w.cross(Rp));
    const Vector3 a_c = w_c.cross(w_c.cross(cb));
    const Vector3 Omega = w_c + bd[0] * k.w1[i] + bd[1] * k.w2[i];
    const Vector3 w1d = w_c.cross(k.w1[i]);
    const Vector3 w2d = (w_c + bd[0] * k.w1[i]).cross(k.w2[i]);
    const Vector3 rhs = a_e - a_c - (bd[0] * w1d + bd[1] * w2d).cross(k.rho[i]) - Omega.cross(Omega.cross(k.rho[i]));
    const Vector2 bdd = uRates(k.N_inv[i], k.n1[i], k.n2[i], rhs);
    r[rods_[i].i1] = bdd[0];
    r[rods_[i].i2] = bdd[1];
  }
  return r;
}

ActiveAnkleModule::VectorQ ActiveAnkleModule::positions(const Vector3& y, const Kinematics& k) const {
  VectorQ q;
  for (int j = 0; j < 3; ++j) {
    q[crank_i_[j]] = y[j];
    q[chain_i_[j]] = k.s[j];
    q[chain_i_[3 + j]] = k.theta[j];
  }
  for (int i = 0; i < 6; ++i) {
    q[rods_[i].i1] = k.b[i][0];
    q[rods_[i].i2] = k.b[i][1];
  }
  return q;
}

void ActiveAnkleModule::write(const Vector3& y, const Vector3& yd, const Kinematics& k, ModuleState& s) const {
  MatrixG G;
  for (int j = 0; j < 3; ++j) G.col(j) = rates(k, Vector3::Unit(j), k.X.col(j));
  s.y = y;
  s.q = positions(y, k);
  s.G = G;
  s.g = bias(k, yd);
  updateActuatorJacobian(s);
}

void ActiveAnkleModule::closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const {
  if (y.size() != 3 || yd.size() != 3) fail("closure needs y and ẏ of size 3");
  const Vector3 y3 = y;
  const Vector3 yd3 = yd;
  if (!y3.allFinite() || !yd3.allFinite()) fail("y or ẏ is not finite");
  auto* work = dynamic_cast<ActiveAnkleWorkspace*>(s.work.get());
  AnklePose pose;
  pose.R = R_A_;
  pose.e = origin0_;
  if (work) pose = work->pose;
  Kinematics k;
  if (const char* why = solve(y3, pose, k)) {
    fail("y = " + triple(y3) + " rad is outside the workspace: " + why);
  }
  // The workspace ends where a joint would leave its URDF limits (the book's ±25° ball joints and
  // link collisions are not in the model).
  const VectorQ q = positions(y3, k);
  for (int c = 0; c < kJoints; ++c) {
    if (q[c] < lower_[c] - kLimitSlack || q[c] > upper_[c] + kLimitSlack) {
      fail("y = " + triple(y3) + " rad is outside the workspace: joint '" + spec().spanning_tree[c] + "' would be at " +
           str(q[c]) + ", beyond its URDF limits [" + str(lower_[c]) + ", " + str(upper_[c]) + "]");
    }
  }
  write(y3, yd3, k, s);
  if (work) work->pose = pose;
}

void ActiveAnkleModule::independentFromActuated(ConstVectorRef u, ModuleState& s) const {
  if (u.size() != 3) fail("independentFromActuated needs u of size 3");
  const Vector3 u3 = u;
  if (!u3.allFinite()) fail("actuator values u are not finite");
  // A named vector: a Ref bound to the expression Vector3::Zero() would be a heap temporary.
  const Vector3 zero = Vector3::Zero();
  closure(u3, zero, s);
}

std::vector<VectorX> ActiveAnkleModule::assemblyModes(ConstVectorRef u) const {
  if (u.size() != 3 || !u.allFinite()) fail("assemblyModes needs 3 finite actuator values");
  const Vector3 u3 = u;
  for (AnklePose pose : platformPoses(u3)) {
    Kinematics k;
    if (solve(u3, pose, k)) continue;
    const VectorQ q = positions(u3, k);
    bool inside = true;
    for (int c = 0; c < kJoints && inside; ++c) {
      inside = q[c] >= lower_[c] - kLimitSlack && q[c] <= upper_[c] + kLimitSlack;
    }
    if (inside) return {VectorX(u3)};
  }
  return {};
}

std::vector<AnklePose> ActiveAnkleModule::platformPoses(const Vector3& y, int grid) const {
  if (!y.allFinite()) fail("platformPoses needs finite crank angles");
  AnklePose reference;
  reference.R = R_A_;
  reference.e = origin0_;
  return active_ankle::forwardKinematicsAll(geometry_, y, reference, grid);
}

void ActiveAnkleModule::closureFrom(const AnklePose& start, ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const {
  auto* work = dynamic_cast<ActiveAnkleWorkspace*>(s.work.get());
  if (!work) fail("closureFrom needs a state made by this module's createState()");
  const AnklePose previous = work->pose;
  work->pose = start;
  try {
    closure(y, yd, s);
  } catch (...) {
    work->pose = previous;
    throw;
  }
}

SubmechanismPtr createActiveAnkleModule(const ModuleSpec& spec, const std::string& source_file) {
  return std::make_shared<ActiveAnkleModule>(spec, source_file);
}

}  // namespace spindle
