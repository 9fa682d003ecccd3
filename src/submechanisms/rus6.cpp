#include "spindle/submechanisms/rus6.hpp"

#include "module_geometry.hpp"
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
using detail::rotation;
using detail::str;

constexpr int kLegs = 6;
constexpr int kJoints = 6 + 3 * kLegs;  // the platform chain and R_i, U_i1, U_i2 per leg
using VectorQ = Eigen::Matrix<double, kJoints, 1>;
using MatrixG = Eigen::Matrix<double, kJoints, 6>;

}  // namespace

struct Rus6Module::Pose : detail::PlatformPose {};

Rus6Module::Pose Rus6Module::pose(const Vector6& y) const { return Pose{detail::platformPoseOf(chain_, y)}; }

SE3 Rus6Module::platformPose(const Vector6& y) const {
  if (!y.allFinite()) fail("y is not finite");
  return pose(y).T;
}

const char* Rus6Module::evaluateActuators(const Vector6& y, Vector6& u, Matrix6* A, int* bad_leg) const {
  if (!y.allFinite()) return "y is not finite";
  const Pose P = pose(y);
  return detail::rusActuators(legs_, chain_, P.T, P.S, length_scale_, options_.enforce_leg_limits, u, A, bad_leg);
}

void Rus6Module::fail(const std::string& reason) const {
  throw NumericalError(source_.empty() ? spec().file_path : source_, moduleLabel(spec()), reason);
}

void Rus6Module::failAt(const Vector6& y, const char* why, int bad_leg) const {
  std::string where;
  if (bad_leg >= 0) {
    where = "leg " + std::to_string(bad_leg + 1) + " ('" + spec().active[static_cast<std::size_t>(bad_leg)] + "'): ";
  }
  fail("y = " + detail::vec6(y) + " is outside the workspace: " + where + why);
}

Vector6 Rus6Module::actuated(const Vector6& y) const {
  Vector6 u;
  int bad = -1;
  if (const char* why = evaluateActuators(y, u, nullptr, &bad)) failAt(y, why, bad);
  return u;
}

Matrix6 Rus6Module::actuatorJacobian(const Vector6& y) const {
  Vector6 u;
  Matrix6 A;
  int bad = -1;
  if (const char* why = evaluateActuators(y, u, &A, &bad)) failAt(y, why, bad);
  return A;
}

double Rus6Module::inverseConditionNumber(const Vector6& y) const {
  const Eigen::JacobiSVD<Matrix6> svd(actuatorJacobian(y));
  const Vector6& sv = svd.singularValues();
  return sv[0] > 0.0 ? sv[5] / sv[0] : 0.0;
}

const char* Rus6Module::solveForward(const Vector6& u, Vector6& y) const {
  return detail::dampedNewton6(
      [this](const Vector6& yy, Vector6& uu, Matrix6* A) { return evaluateActuators(yy, uu, A); }, u, y,
      options_.max_iterations, options_.tolerance);
}

std::vector<SE3> Rus6Module::platformPoses(const Vector6& u) const {
  if (!u.allFinite()) fail("platformPoses needs finite crank angles");
  detail::StewartLegs legs;
  for (int i = 0; i < kLegs; ++i) {
    const Leg& leg = legs_[static_cast<std::size_t>(i)];
    legs.a[i] = leg.a + leg.R0 * (rotation(leg.a0, u[i]) * leg.X1.p);  // the crank end (U centre)
    legs.b[i] = leg.p;
    legs.length[i] = leg.o.norm();
  }
  return detail::platformAssemblies(legs, platformPose(Vector6::Zero()), length_scale_);
}

std::vector<VectorX> Rus6Module::assemblyModes(ConstVectorRef u) const {
  if (u.size() != 6 || !u.allFinite()) fail("assemblyModes needs 6 finite crank angles");
  const Vector6 u6 = u;
  return detail::modesInWorkspace(
      chain_, platformPoses(u6), u6, length_scale_,
      [this](const Vector6& y, Vector6& uy) { return evaluateActuators(y, uy, nullptr); },
      [this](const Vector6& uu, Vector6& y) { return solveForward(uu, y); },
      [this](const Vector6& y) { return pose(y).T; });
}

ModuleState Rus6Module::createState() const {
  ModuleState s = Submechanism::createState();
  const Vector6 zero = Vector6::Zero();
  closeAt(zero, zero, s);
  return s;
}

void Rus6Module::closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const {
  if (y.size() != 6 || yd.size() != 6) fail("closure needs y and ẏ of size 6");
  const Vector6 y6 = y;
  const Vector6 yd6 = yd;
  closeAt(y6, yd6, s);
}

void Rus6Module::closeAt(const Vector6& y, const Vector6& yd, ModuleState& s) const {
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

void Rus6Module::independentFromActuated(ConstVectorRef u, ModuleState& s) const {
  if (u.size() != 6) fail("independentFromActuated needs u of size 6");
  const Vector6 u6 = u;
  if (!u6.allFinite()) fail("actuator values u are not finite");
  Vector6 y = s.y.size() == 6 && s.y.allFinite() ? Vector6(s.y) : Vector6::Zero();
  if (const char* why = solveForward(u6, y)) fail("actuator values u = " + detail::vec6(u6) + " rad: " + why);
  const Vector6 zero = Vector6::Zero();
  closeAt(y, zero, s);
}

// Reads the geometry from the URDF with a named ModelError for each way it can fail to be a
// 6-RUS: a long, linear sequence of checks, which split up would only scatter.
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
Rus6Module::Rus6Module(const ModuleSpec& spec, const std::string& source_file, const Rus6Options& options)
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
  if (file.empty()) throw ModelError(source_file, who, "a 6-RUS module needs a file_path to its URDF");
  if (spec.spanning_tree.size() != kJoints) {
    throw ModelError(source_file, who,
                     "a 6-RUS module has 24 spanning-tree joints (six platform joints and per leg R, U1, U2), not " +
                         count(spec.spanning_tree));
  }
  if (spec.independent.size() != 6) {
    throw ModelError(source_file, who,
                     "a 6-RUS module has six independent joints (the platform chain), not " + count(spec.independent));
  }
  if (spec.active.size() != kLegs) {
    throw ModelError(source_file, who, "a 6-RUS module has six active joints (the cranks), not " + count(spec.active));
  }
  detail::requireJointsInSpanningTree(spec, source_file, who);

  const Model model = loadUrdf(file);
  const auto bad = [&](const std::string& reason) { throw ModelError(file, who, reason + "; not a 6-RUS"); };
  const auto misfit = [&](const std::string& reason) { throw NotClosedForm(file, who, reason); };
  for (const std::string& j : spec.spanning_tree) {
    if (std::none_of(model.joint_name.begin(), model.joint_name.end(), [&](const std::string& n) { return n == j; })) {
      bad("joint '" + j + "' is not in the URDF");
    }
  }
  const detail::PlatformChainRoles roles = detail::readPlatformChain(model, spec, chain_, bad);
  const int first = roles.first;
  const int base = roles.base;
  const int platform = roles.platform;
  base_link_ = model.body_name[base];
  platform_link_ = model.body_name[platform];

  length_scale_ = detail::readRusLegs(model, spec, base, first, platform, legs_, "platform chain", bad, misfit);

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
    bad("the cranks do not determine the platform at q = 0 (singular actuator Jacobian): do the rods end on link '" +
        platform_link_ + "'?");
  }
}

SubmechanismPtr createRus6Module(const ModuleSpec& spec, const std::string& source_file) {
  try {
    return std::make_shared<Rus6Module>(spec, source_file);
  } catch (const Rus6Module::NotClosedForm& e) {
    return detail::numericalRus(spec, source_file, e.reason());
  }
}

}  // namespace spindle
