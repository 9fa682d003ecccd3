#include "spindle/submechanisms/rus3.hpp"

#include "module_geometry.hpp"
#include "newton3.hpp"
#include "rus_leg.hpp"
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
using detail::revoluteTwist;
using detail::rotation;
using detail::str;

constexpr int kLegs = 3;
constexpr int kJoints = 3 + 3 * kLegs;  // the central chain and R_i, U_i1, U_i2 per leg
using VectorQ = Eigen::Matrix<double, kJoints, 1>;
using MatrixG = Eigen::Matrix<double, kJoints, 3>;
// Two roots of the forward map are one assembly mode if their platform rotations agree to this.
constexpr double kSameOrientation = 1e-8;
// Newton steps from a seed of the assembly-mode search (coarse seeds need more than a warm start).
constexpr int kSeedIterations = 60;

std::string vec3(const Vector3& x) { return "(" + str(x[0]) + ", " + str(x[1]) + ", " + str(x[2]) + ")"; }

}  // namespace

// The platform pose in the base frame and the unit twists of the central joints (base frame,
// chain order from the base).
struct Rus3Module::Pose {
  SE3 T;
  std::array<Motion, 3> S;
};

Rus3Module::Pose Rus3Module::pose(const Vector3& y) const {
  Pose P;
  for (std::size_t k = 0; k < chain_.size(); ++k) {
    const ChainJoint& c = chain_[k];
    const SE3 Tj = P.T * c.X;
    P.S[k] = revoluteTwist(Tj.R * c.axis, Tj.p);
    P.T = SE3(Tj.R * rotation(c.axis, y[c.yi]), Tj.p);
  }
  return P;
}

SE3 Rus3Module::platformPose(const Vector3& y) const {
  if (!y.allFinite()) fail("y is not finite");
  return pose(y).T;
}

const char* Rus3Module::evaluateActuators(const Vector3& y, Vector3& u, Matrix3* A, int* bad_leg) const {
  if (!y.allFinite()) return "y is not finite";
  const Pose P = pose(y);
  return detail::rusActuators(legs_, chain_, P.T, P.S, length_scale_, options_.enforce_leg_limits, u, A, bad_leg);
}

void Rus3Module::fail(const std::string& reason) const {
  throw NumericalError(source_.empty() ? spec().file_path : source_, moduleLabel(spec()), reason);
}

void Rus3Module::failAt(const Vector3& y, const char* why, int bad_leg) const {
  std::string where;
  if (bad_leg >= 0) {
    where = "leg " + std::to_string(bad_leg + 1) + " ('" + spec().active[static_cast<std::size_t>(bad_leg)] + "'): ";
  }
  fail("y = " + vec3(y) + " rad is outside the workspace: " + where + why);
}

Vector3 Rus3Module::actuated(const Vector3& y) const {
  Vector3 u;
  int bad = -1;
  if (const char* why = evaluateActuators(y, u, nullptr, &bad)) failAt(y, why, bad);
  return u;
}

Matrix3 Rus3Module::actuatorJacobian(const Vector3& y) const {
  Vector3 u;
  Matrix3 A;
  int bad = -1;
  if (const char* why = evaluateActuators(y, u, &A, &bad)) failAt(y, why, bad);
  return A;
}

double Rus3Module::inverseConditionNumber(const Vector3& y) const {
  const Eigen::JacobiSVD<Matrix3> svd(actuatorJacobian(y));
  const Vector3& sv = svd.singularValues();
  return sv[0] > 0.0 ? sv[2] / sv[0] : 0.0;
}

std::vector<Vector3> Rus3Module::forwardSolutions(const Vector3& u, int seed_grid) const {
  if (!u.allFinite()) fail("forwardSolutions needs finite actuator values");
  const auto evaluate = [this](const Vector3& yy, Vector3& uu, Matrix3* A) { return evaluateActuators(yy, uu, A); };
  const auto solve = [&](Vector3& y) {
    return detail::dampedNewton3(evaluate, u, y, kSeedIterations, options_.tolerance, false);
  };
  const auto same = [this](const Vector3& a, const Vector3& b) {
    return (pose(a).T.R - pose(b).T.R).cwiseAbs().maxCoeff() < kSameOrientation;
  };
  return detail::modesFromSeedGrid3(solve, same, seed_grid > 0 ? seed_grid : options_.seed_grid);
}

std::vector<VectorX> Rus3Module::assemblyModes(ConstVectorRef u) const {
  if (u.size() != 3 || !u.allFinite()) fail("assemblyModes needs 3 finite actuator values");
  std::vector<VectorX> out;
  for (const Vector3& y : forwardSolutions(Vector3(u))) out.emplace_back(y);
  return out;
}

ModuleState Rus3Module::createState() const {
  ModuleState s = Submechanism::createState();
  const Vector3 zero = Vector3::Zero();
  closeAt(zero, zero, s);
  return s;
}

void Rus3Module::closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const {
  if (y.size() != 3 || yd.size() != 3) fail("closure needs y and ẏ of size 3");
  const Vector3 y3 = y;
  const Vector3 yd3 = yd;
  closeAt(y3, yd3, s);
}

void Rus3Module::closeAt(const Vector3& y, const Vector3& yd, ModuleState& s) const {
  if (!y.allFinite() || !yd.allFinite()) fail("y or ẏ is not finite");
  const Pose P = pose(y);
  // The platform's twist and its acceleration at ÿ = 0: each joint's screw moves with the links
  // before it.
  Motion V_P;
  Motion A_P;
  std::array<Motion, 3> S_y;  // the chain's twists in y order
  for (std::size_t k = 0; k < chain_.size(); ++k) {
    const Motion Sk = P.S[k] * yd[chain_[k].yi];
    A_P += V_P.cross(Sk);
    V_P += Sk;
    S_y[static_cast<std::size_t>(chain_[k].yi)] = P.S[k];
  }

  VectorQ q = VectorQ::Zero();
  VectorQ g = VectorQ::Zero();
  MatrixG G = MatrixG::Zero();
  for (const ChainJoint& c : chain_) {
    q[c.coord] = y[c.yi];
    G(c.coord, c.yi) = 1.0;
  }

  for (std::size_t i = 0; i < legs_.size(); ++i) {
    const Leg& leg = legs_[i];
    detail::RusLegState l;
    if (const char* why = detail::solveRusLeg(leg, P.T, length_scale_, options_.enforce_leg_limits, l)) {
      failAt(y, why, static_cast<int>(i));
    }
    detail::rusLegClosure(leg, l, S_y, V_P, A_P, q, G, g);
  }

  s.y = y;
  s.q = q;
  s.G = G;
  s.g = g;
  updateActuatorJacobian(s);
}

void Rus3Module::independentFromActuated(ConstVectorRef u, ModuleState& s) const {
  if (u.size() != 3) fail("independentFromActuated needs u of size 3");
  const Vector3 u3 = u;
  if (!u3.allFinite()) fail("actuator values u are not finite");
  Vector3 y = s.y.size() == 3 && s.y.allFinite() ? Vector3(s.y) : Vector3::Zero();
  if (const char* why = detail::dampedNewton3(
          [this](const Vector3& yy, Vector3& uu, Matrix3* A) { return evaluateActuators(yy, uu, A); }, u3, y,
          options_.max_iterations, options_.tolerance, true)) {
    fail("actuator values u = " + vec3(u3) + " rad: " + why);
  }
  const Vector3 zero = Vector3::Zero();
  closeAt(y, zero, s);
}

// Reads the geometry from the URDF with a named ModelError for each way it can fail to be a
// 3-RUS: a long, linear sequence of checks, which split up would only scatter.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
Rus3Module::Rus3Module(const ModuleSpec& spec, const std::string& source_file, const Rus3Options& options)
    : Submechanism(spec, kJoints, kJoints, 3, 3, kLegs,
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
  if (file.empty()) throw ModelError(source_file, who, "a 3-RUS module needs a file_path to its URDF");
  if (spec.spanning_tree.size() != kJoints) {
    throw ModelError(source_file, who,
                     "a 3-RUS module has 12 spanning-tree joints (three central revolutes and per leg R, U1, U2), "
                     "not " +
                         count(spec.spanning_tree));
  }
  if (spec.independent.size() != 3) {
    throw ModelError(
        source_file, who,
        "a 3-RUS module has three independent joints (the central spherical joint), not " + count(spec.independent));
  }
  if (spec.active.size() != kLegs) {
    throw ModelError(source_file, who,
                     "a 3-RUS module has three active joints (the cranks), not " + count(spec.active));
  }
  detail::requireJointsInSpanningTree(spec, source_file, who);

  const Model model = loadUrdf(file);
  const auto bad = [&](const std::string& reason) { throw ModelError(file, who, reason + "; not a 3-RUS"); };
  const auto misfit = [&](const std::string& reason) { throw NotClosedForm(file, who, reason); };
  for (const std::string& j : spec.spanning_tree) {
    if (std::none_of(model.joint_name.begin(), model.joint_name.end(), [&](const std::string& n) { return n == j; })) {
      bad("joint '" + j + "' is not in the URDF");
    }
  }
  const auto coord = [&](int body) { return body <= 0 ? -1 : indexOf(spec.spanning_tree, model.joint_name[body]); };
  const auto inModule = [&](int body) { return coord(body) >= 0; };
  const auto independent = [&](int body) { return body > 0 && indexOf(spec.independent, model.joint_name[body]) >= 0; };
  const auto revolute = [&](int body) { return model.joint_type[body] == JointType::Revolute; };
  const auto moduleChildren = [&](int body) { return detail::moduleChildren(model, spec, body); };

  // The central chain: the independent joint whose parent is outside the module, then each next
  // one on the previous one's link.
  int first = -1;
  for (const std::string& name : spec.independent) {
    const int j = model.jointIndex(name);
    if (inModule(model.parent[j])) continue;
    if (first >= 0) {
      bad("independent joints '" + model.joint_name[first] + "' and '" + name + "' both hang from outside the module");
    }
    first = j;
  }
  if (first < 0) bad("no independent joint hangs from the module's base link");
  const int base = model.parent[first];
  int body = first;
  for (std::size_t k = 0; k < chain_.size(); ++k) {
    if (!independent(body)) {
      bad("the independent joints must form one chain of three joints from the base link; '" + model.joint_name[body] +
          "' follows '" + model.joint_name[model.parent[body]] + "'");
    }
    if (!revolute(body)) bad("central joint '" + model.joint_name[body] + "' must be revolute");
    ChainJoint& c = chain_[k];
    c.X = model.joint_placement[body];
    c.axis = model.axis[body];
    c.coord = coord(body);
    c.yi = indexOf(spec.independent, model.joint_name[body]);
    const std::vector<int> next = moduleChildren(body);
    if (k + 1 < chain_.size()) {
      if (next.size() != 1) {
        bad("central joint '" + model.joint_name[body] +
            "' must carry exactly one module joint (the next central joint)");
      }
      body = next[0];
    } else if (!next.empty()) {
      bad("'" + model.joint_name[next[0]] + "' hangs from the platform; the legs end in spherical cut joints");
    }
  }
  const int platform = body;
  base_link_ = model.body_name[base];
  platform_link_ = model.body_name[platform];

  length_scale_ = detail::readRusLegs(model, spec, base, first, platform, legs_, "central joint", bad, misfit);

  // The chain must turn the platform in three independent directions at q = 0.
  const Pose P0 = pose(Vector3::Zero());
  Matrix3 W0;
  for (std::size_t k = 0; k < chain_.size(); ++k) W0.col(static_cast<Eigen::Index>(k)) = P0.S[k].w;
  const Eigen::JacobiSVD<Matrix3> svd_chain(W0);
  if (!(svd_chain.singularValues()[2] > 1e-6 * svd_chain.singularValues()[0])) {
    bad("the three central joints do not turn the platform about three independent axes at q = 0");
  }

  // The reference configuration must close at q = 0 and be no actuation singularity.
  ModuleState s0 = Submechanism::createState();
  const Vector3 zero = Vector3::Zero();
  try {
    closeAt(zero, zero, s0);
  } catch (const NumericalError& e) {
    misfit(std::string("y = 0 is outside the workspace: ") + e.reason());
  }
  if (s0.q.cwiseAbs().maxCoeff() > 1e-9) {
    misfit("the closed form does not reproduce q = 0 at y = 0 (off by " + str(s0.q.cwiseAbs().maxCoeff()) + ")");
  }
  const Matrix3 A0 = s0.Gu;
  const Eigen::JacobiSVD<Matrix3> svd(A0);
  if (!(svd.singularValues()[2] > 1e-6 * svd.singularValues()[0])) {
    bad("the cranks do not determine the platform at q = 0 (singular actuator Jacobian): do the rods end on link '" +
        platform_link_ + "'?");
  }
}

SubmechanismPtr createRus3Module(const ModuleSpec& spec, const std::string& source_file) {
  try {
    return std::make_shared<Rus3Module>(spec, source_file);
  } catch (const Rus3Module::NotClosedForm& e) {
    return detail::numericalRus(spec, source_file, e.reason());
  }
}

}  // namespace spindle
