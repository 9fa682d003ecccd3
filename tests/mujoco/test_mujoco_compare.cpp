// Independent-engine check: spindle's joint-space mass matrix (crba), bias forces
// (nonLinearEffects), gravity (generalizedGravity) and inverse dynamics (rnea) against MuJoCo's
// qM (expanded with mj_fullM), qfrc_bias and mj_rne, on published robot models.
//
// MuJoCo's URDF import needs a few changes to these files. Each model is written once into a
// temporary directory as a repaired copy, and BOTH engines load that same copy, so the comparison
// is between identical data. The repairs (function writeRepairedCopy) are:
//   1. every <visual> and <collision> element is removed (the meshes are not shipped, and
//      collision geoms would give MuJoCo a reason to derive inertia from geometry);
//   2. every <dynamics> element is removed: MuJoCo 2.2.2 imports <dynamics damping> as joint
//      damping (0.5 on the iiwa), which spindle does not model. Damping acts through
//      qfrc_passive, not qM or qfrc_bias, but the test asserts damping, frictionloss and armature
//      are all zero in the MuJoCo model anyway;
//   3. <mujoco><compiler discardvisual="true" fusestatic="false" balanceinertia="false"
//      strippath="false"/></mujoco> is added inside <robot>. By default MuJoCo fuses the links
//      of fixed joints into their parents for URDF input; with fusestatic off each URDF link is
//      its own MuJoCo body (checked below, link by link), while spindle folds them into the
//      parent body (the dynamics are the same). balanceinertia off keeps MuJoCo from quietly
//      changing inertias;
//   4. link inertias (see repairInertial for the details and the reason of each):
//      a. moving links without mass (RH5 Head_Act1..3_Link) get 1e-3 kg and 1e-6 kg m² · 1;
//      b. inertias MuJoCo rejects (not positive definite, triangle inequality) would become
//         isotropic — none of the tested models needs it;
//      c. every full inertia tensor is restated in its principal axes (rpy + diagonal), because
//         MuJoCo's own diagonalisation of a full tensor is accurate to only ~1e-6 relative.
// <limit> elements are kept: MuJoCo turns them into joint limits (jnt_range), which act only
// through the constraint solver and change neither qM nor qfrc_bias. The URDF root link is
// welded to the world by both engines (MuJoCo adds no free joint; checked: njnt = spindle's
// joint count, all hinges/slides), so the comparison is fixed-base.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <tinyxml.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "spindle/algorithms/crba.hpp"
#include "spindle/algorithms/rnea.hpp"
#include "spindle/io/urdf.hpp"
#include "spindle/model/data.hpp"
#include "test_models.hpp"

namespace spindle::test {
namespace {

constexpr double kTol = 1e-8;

/// ‖a − b‖∞ / ‖b‖∞ (0 when both vanish): for quantities far from unit size, such as link inertias.
double scaledErr(const MatrixX& a, const MatrixX& b) {
  const double d = (a - b).cwiseAbs().maxCoeff(), s = b.cwiseAbs().maxCoeff();
  return s > 0.0 ? d / s : d;
}

// ---------------------------------------------------------------------------------------------
// Repaired URDF copies.

double numberAttr(const TiXmlElement* e, const char* name, double fallback = 0.0) {
  const char* s = e ? e->Attribute(name) : nullptr;
  return s ? std::strtod(s, nullptr) : fallback;
}

void setNumber(TiXmlElement* e, const char* name, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  e->SetAttribute(name, buf);
}

void removeChildren(TiXmlElement* parent, const char* tag) {
  while (TiXmlElement* c = parent->FirstChildElement(tag)) parent->RemoveChild(c);
}

/// Inertial data of one link of a URDF copy: mass, centre of mass and rotational inertia about
/// the centre of mass, both in the link frame.
struct LinkInertial {
  double mass = 0.0;
  Vector3 com = Vector3::Zero();
  Matrix3 I = Matrix3::Zero();
};

Vector3 vectorAttr(const TiXmlElement* e, const char* name) {
  Vector3 x = Vector3::Zero();
  if (const char* s = e ? e->Attribute(name) : nullptr) {
    std::istringstream in(s);
    in >> x[0] >> x[1] >> x[2];
  }
  return x;
}

void setVector(TiXmlElement* e, const char* name, const Vector3& x) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g", x[0], x[1], x[2]);
  e->SetAttribute(name, buf);
}

LinkInertial readInertial(const TiXmlElement* link) {
  LinkInertial li;
  const TiXmlElement* inertial = link->FirstChildElement("inertial");
  if (!inertial) return li;
  const TiXmlElement* origin = inertial->FirstChildElement("origin");
  const TiXmlElement* inertia = inertial->FirstChildElement("inertia");
  li.mass = numberAttr(inertial->FirstChildElement("mass"), "value");
  li.com = vectorAttr(origin, "xyz");
  const Vector3 rpy = vectorAttr(origin, "rpy");
  Matrix3 I;
  I << numberAttr(inertia, "ixx"), numberAttr(inertia, "ixy"), numberAttr(inertia, "ixz"),  //
      numberAttr(inertia, "ixy"), numberAttr(inertia, "iyy"), numberAttr(inertia, "iyz"),   //
      numberAttr(inertia, "ixz"), numberAttr(inertia, "iyz"), numberAttr(inertia, "izz");
  const Matrix3 R = rotationFromRPY(rpy[0], rpy[1], rpy[2]);
  li.I = R * I * R.transpose();
  return li;
}

/// URDF roll-pitch-yaw of a rotation, R = Rz(yaw) Ry(pitch) Rx(roll) (valid away from |pitch| = π/2).
Vector3 rpyOf(const Matrix3& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0))),
          std::atan2(R(1, 0), R(0, 0))};
}

/// Writes `li` into the <inertial> of `link` in principal axes: origin xyz = centre of mass,
/// origin rpy = principal axes, diagonal <inertia>. Among the equivalent axis orderings and signs
/// the one farthest from the roll-pitch-yaw singularity is used.
void writePrincipal(TiXmlElement* link, const LinkInertial& li) {
  Eigen::SelfAdjointEigenSolver<Matrix3> es(li.I);
  const Matrix3 V = es.eigenvectors();
  const Vector3 l = es.eigenvalues();
  static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  Matrix3 best_R = Matrix3::Identity();
  Vector3 best_l = l;
  double best_c = -1.0;
  for (const auto& p : perms) {
    for (int signs = 0; signs < 8; ++signs) {
      Matrix3 R;
      Vector3 d;
      for (int k = 0; k < 3; ++k) {
        R.col(k) = V.col(p[k]) * (((signs >> k) & 1) ? -1.0 : 1.0);
        d[k] = l[p[k]];
      }
      if (R.determinant() < 0.0) continue;
      const double c = std::hypot(R(0, 0), R(1, 0));  // |cos pitch|
      if (c > best_c) {
        best_c = c;
        best_R = R;
        best_l = d;
      }
    }
  }
  TiXmlElement* inertial = link->FirstChildElement("inertial");
  TiXmlElement* origin = inertial->FirstChildElement("origin");
  if (!origin) origin = inertial->InsertEndChild(TiXmlElement("origin"))->ToElement();
  TiXmlElement* mass = inertial->FirstChildElement("mass");
  if (!mass) mass = inertial->InsertEndChild(TiXmlElement("mass"))->ToElement();
  TiXmlElement* inertia = inertial->FirstChildElement("inertia");
  if (!inertia) inertia = inertial->InsertEndChild(TiXmlElement("inertia"))->ToElement();
  setVector(origin, "xyz", li.com);
  setVector(origin, "rpy", rpyOf(best_R));
  setNumber(mass, "value", li.mass);
  setNumber(inertia, "ixx", best_l[0]);
  setNumber(inertia, "iyy", best_l[1]);
  setNumber(inertia, "izz", best_l[2]);
  for (const char* k : {"ixy", "ixz", "iyz"}) setNumber(inertia, k, 0.0);
}

/// Repair 4, for one link with an <inertial>:
///  a. A link moved by a (non-fixed) joint with mass below 1e-6 kg — in the RH5 only the massless
///     head actuators Head_Act1..3 — gets mass 1e-3 kg and rotational inertia 1e-6 kg m² · 1 about
///     its frame origin: MuJoCo refuses moving bodies with mass or inertia below mjMINVAL
///     ("mass and inertia of moving bodies must be larger than mjMINVAL"), and spindle's M would be
///     singular there.
///  b. An inertia whose principal moments are not all positive or violate the triangle inequality
///     (MuJoCo rejects it; spindle only warns) is replaced by an isotropic one with the same trace
///     (at least 1e-9 kg m²), mass and centre of mass kept. (None of the models tested needs it.)
///  c. Every remaining inertia with products of inertia is rewritten in its principal axes
///     (origin rpy + diagonal <inertia>, eigen-decomposed by Eigen in double precision): given a
///     full tensor, MuJoCo 2.2.2 diagonalises it itself with an iterative routine that stops early
///     (observed: LLHip3_Link ixx 0.020383 imported as 0.0203829876, ixz 0.0047264 as
///     0.0047264211), which alone makes M differ by ~2e-8 relative. The rewritten tensor equals
///     the original to ~1e-16 relative (checked in the test).
/// Massless links of fixed joints (pure frames) are left alone. Returns what was changed.
std::string repairInertial(TiXmlElement* link, bool moved_by_joint, int& rewritten) {
  TiXmlElement* inertial = link->FirstChildElement("inertial");
  LinkInertial li = readInertial(link);
  const std::string name = link->Attribute("name");
  std::ostringstream note;
  if (moved_by_joint && li.mass < 1e-6) {
    if (!inertial) inertial = link->InsertEndChild(TiXmlElement("inertial"))->ToElement();
    note << "link '" << name << "': moving link with mass " << li.mass << " kg given mass 1e-3 kg, inertia 1e-6 kg m^2 "
         << "(isotropic, at the link origin)";
    li.mass = 1e-3;
    li.com.setZero();
    li.I = 1e-6 * Matrix3::Identity();
    writePrincipal(link, li);
    return note.str();
  }
  if (!inertial || (li.mass == 0.0 && li.I.isZero(0.0))) return "";
  const Vector3 l = Eigen::SelfAdjointEigenSolver<Matrix3>(li.I).eigenvalues();  // ascending
  if (!(l[0] > 0.0) || l[0] + l[1] < l[2]) {
    const double d = std::max(li.I.trace() / 3.0, 1e-9);
    note << "link '" << name << "': principal moments (" << l.transpose()
         << ") would be rejected by MuJoCo, replaced by isotropic " << d << " kg m^2";
    li.I = d * Matrix3::Identity();
    writePrincipal(link, li);
    return note.str();
  }
  const bool diagonal = li.I(0, 1) == 0.0 && li.I(0, 2) == 0.0 && li.I(1, 2) == 0.0;
  if (!diagonal) {
    writePrincipal(link, li);
    ++rewritten;
  }
  return "";
}

struct RepairedCopy {
  std::string path;
  std::vector<std::string> notes;             ///< repairs 4a and 4b
  std::map<std::string, LinkInertial> links;  ///< inertial data of each link of the copy
  int rewritten = 0;                          ///< links restated in principal axes (repair 4c)
  double max_rewrite_error = 0.0;             ///< of repair 4c, scaledErr of the tensor
};

RepairedCopy writeRepairedCopy(const std::string& source, const std::string& tag) {
  TiXmlDocument doc;
  if (!doc.LoadFile(source.c_str())) throw std::runtime_error("cannot read " + source);
  TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw std::runtime_error(source + ": no <robot>");
  RepairedCopy out;
  std::set<std::string> moved;  // child links of non-fixed joints
  for (TiXmlElement* joint = robot->FirstChildElement("joint"); joint; joint = joint->NextSiblingElement("joint")) {
    removeChildren(joint, "dynamics");
    const TiXmlElement* child = joint->FirstChildElement("child");
    const char* type = joint->Attribute("type");
    if (child && child->Attribute("link") && type && std::string(type) != "fixed")
      moved.insert(child->Attribute("link"));
  }
  for (TiXmlElement* link = robot->FirstChildElement("link"); link; link = link->NextSiblingElement("link")) {
    removeChildren(link, "visual");
    removeChildren(link, "collision");
    const std::string name = link->Attribute("name") ? link->Attribute("name") : "";
    const LinkInertial original = readInertial(link);
    const std::string note = repairInertial(link, moved.count(name) > 0, out.rewritten);
    if (!note.empty()) out.notes.push_back(note);
    out.links[name] = readInertial(link);
    if (note.empty()) out.max_rewrite_error = std::max(out.max_rewrite_error, scaledErr(out.links[name].I, original.I));
  }
  removeChildren(robot, "mujoco");
  auto* mj = new TiXmlElement("mujoco");
  auto* compiler = new TiXmlElement("compiler");
  compiler->SetAttribute("discardvisual", "true");
  compiler->SetAttribute("fusestatic", "false");
  compiler->SetAttribute("balanceinertia", "false");
  compiler->SetAttribute("strippath", "false");
  mj->LinkEndChild(compiler);
  robot->LinkEndChild(mj);

  const auto dir = std::filesystem::temp_directory_path() / "spindle_mujoco_test";
  std::filesystem::create_directories(dir);
  // One file per process, so that concurrent runs (ctest -j, several users) do not collide.
  out.path = (dir / (tag + "_repaired_" + std::to_string(::getpid()) + ".urdf")).string();
  if (!doc.SaveFile(out.path.c_str())) throw std::runtime_error("cannot write " + out.path);
  return out;
}

// ---------------------------------------------------------------------------------------------
// MuJoCo RAII.

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

struct Case {
  std::string name;
  std::string urdf;  // relative to models/
  int expected_nv;
};

std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.name; }

class MujocoCompare : public ::testing::TestWithParam<Case> {};

TEST_P(MujocoCompare, MassMatrixAndBiasForces) {
  const Case& c = GetParam();
  const RepairedCopy copy = writeRepairedCopy(modelPath(c.urdf), c.name);
  struct RemoveOnExit {
    std::string path;
    ~RemoveOnExit() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
  } remove_copy{copy.path};
  for (const std::string& n : copy.notes) std::cout << "[repair " << c.name << "] " << n << "\n";

  const Model model = loadUrdf(copy.path);
  ASSERT_EQ(model.nv, c.expected_nv);
  ASSERT_FALSE(model.floating_base);
  ASSERT_TRUE(model.armature.isZero(0.0));
  for (const std::string& w : model.warnings) std::cout << "[spindle warning " << c.name << "] " << w << "\n";

  char err[1000] = "";
  MjModelPtr m(mj_loadXML(copy.path.c_str(), nullptr, err, sizeof err));
  ASSERT_TRUE(m) << "MuJoCo rejected " << copy.path << ": " << err;
  if (err[0]) std::cout << "[mujoco warning " << c.name << "] " << err << "\n";
  MjDataPtr d(mj_makeData(m.get()));
  EXPECT_LE(copy.max_rewrite_error, 1e-14) << "principal-axes rewrite of the inertias (repair 4c)";

  // Import check, independent of spindle: every MuJoCo body is one link of the copy (fusestatic
  // off) with that link's mass, centre of mass and rotational inertia.
  ASSERT_EQ(static_cast<std::size_t>(m->nbody - 1), copy.links.size());
  double err_import = 0.0;
  for (int b = 1; b < m->nbody; ++b) {
    const char* body = mj_id2name(m.get(), mjOBJ_BODY, b);
    ASSERT_TRUE(body && copy.links.count(body)) << "MuJoCo body " << b << " is no link of the copy";
    const LinkInertial& li = copy.links.at(body);
    const Quaternion iq(m->body_iquat[4 * b], m->body_iquat[4 * b + 1], m->body_iquat[4 * b + 2],
                        m->body_iquat[4 * b + 3]);
    const Matrix3 R = iq.normalized().toRotationMatrix();
    const Matrix3 I =
        R * Vector3(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]).asDiagonal() *
        R.transpose();
    EXPECT_NEAR(m->body_mass[b], li.mass, 1e-14 * li.mass) << body;
    if (li.mass > 0.0) {
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(m->body_ipos[3 * b + k], li.com[k], 1e-14) << body;
    }
    const double e = scaledErr(I, li.I);
    EXPECT_LE(e, 1e-12) << body << ": MuJoCo inertia\n" << I << "\ncopy\n" << li.I;
    err_import = std::max(err_import, e);
  }

  // The MuJoCo model must be the same fixed-base tree: one hinge/slide per spindle joint, no free
  // joint, nothing in qM or qfrc_bias that spindle does not model.
  ASSERT_EQ(m->nv, model.nv);
  ASSERT_EQ(m->nq, model.nq);
  ASSERT_EQ(m->njnt, model.nbodies - 1);
  for (int k = 0; k < 3; ++k) ASSERT_DOUBLE_EQ(m->opt.gravity[k], model.gravity[k]);
  for (int i = 0; i < m->nv; ++i) {
    EXPECT_EQ(m->dof_armature[i], 0.0);
    EXPECT_EQ(m->dof_damping[i], 0.0);
    EXPECT_EQ(m->dof_frictionloss[i], 0.0);
  }
  // Name map: spindle velocity coordinate -> MuJoCo dof, spindle position coordinate -> qpos.
  std::vector<int> dof(model.nv, -1), qadr(model.nq, -1);
  for (int i = 1; i < model.nbodies; ++i) {
    const int j = mj_name2id(m.get(), mjOBJ_JOINT, model.joint_name[i].c_str());
    ASSERT_GE(j, 0) << "MuJoCo has no joint '" << model.joint_name[i] << "'";
    const int type = m->jnt_type[j];
    if (model.joint_type[i] == JointType::Revolute) {
      ASSERT_EQ(type, mjJNT_HINGE) << model.joint_name[i];
    } else {
      ASSERT_EQ(model.joint_type[i], JointType::Prismatic);
      ASSERT_EQ(type, mjJNT_SLIDE) << model.joint_name[i];
    }
    EXPECT_EQ(m->qpos0[m->jnt_qposadr[j]], 0.0) << model.joint_name[i];
    dof[model.idx_v[i]] = m->jnt_dofadr[j];
    qadr[model.idx_q[i]] = m->jnt_qposadr[j];
    // The moved link is the MuJoCo body carrying the joint.
    EXPECT_STREQ(mj_id2name(m.get(), mjOBJ_BODY, m->jnt_bodyid[j]), model.body_name[i].c_str());
  }

  Data data(model);
  MatrixX M_mj(model.nv, model.nv);
  std::vector<mjtNum> dense(static_cast<std::size_t>(m->nv) * m->nv), tau_mj(m->nv);
  VectorX bias_mj(model.nv), g_mj(model.nv), rnea_mj(model.nv);
  std::mt19937 rng(20240611);
  constexpr int kConfigs = 20;
  double err_M = 0.0, err_bias = 0.0, err_g = 0.0, err_rnea = 0.0;

  for (int n = 0; n < kConfigs; ++n) {
    // Half the samples within the URDF limits, half anywhere (limits do not enter the dynamics).
    VectorX q = randomConfiguration(model, rng);
    if (n % 2 == 1) {
      q = M_PI * randomVector(model.nq, rng);
      for (int i = 1; i < model.nbodies; ++i)
        if (model.joint_type[i] == JointType::Prismatic) q[model.idx_q[i]] *= 0.05 / M_PI;
    }
    const VectorX v = 2.0 * randomVector(model.nv, rng);
    const VectorX a = 5.0 * randomVector(model.nv, rng);

    // MuJoCo, with velocity: qM and qfrc_bias.
    mj_resetData(m.get(), d.get());
    for (int k = 0; k < model.nq; ++k) d->qpos[qadr[k]] = q[k];
    for (int k = 0; k < model.nv; ++k) d->qvel[dof[k]] = v[k];
    mj_forward(m.get(), d.get());
    mj_fullM(m.get(), dense.data(), d->qM);
    for (int r = 0; r < model.nv; ++r) {
      bias_mj[r] = d->qfrc_bias[dof[r]];
      for (int s = 0; s < model.nv; ++s) M_mj(r, s) = dense[static_cast<std::size_t>(dof[r]) * m->nv + dof[s]];
    }
    // Inverse dynamics: mj_rne with flg_acc = 1 uses d->qacc and the kinematics of mj_forward.
    for (int k = 0; k < model.nv; ++k) d->qacc[dof[k]] = a[k];
    mj_rne(m.get(), d.get(), 1, tau_mj.data());
    for (int r = 0; r < model.nv; ++r) rnea_mj[r] = tau_mj[dof[r]];
    // Gravity alone: zero velocity, flg_acc = 0.
    mj_resetData(m.get(), d.get());
    for (int k = 0; k < model.nq; ++k) d->qpos[qadr[k]] = q[k];
    mj_forward(m.get(), d.get());
    mj_rne(m.get(), d.get(), 0, tau_mj.data());
    for (int r = 0; r < model.nv; ++r) g_mj[r] = tau_mj[dof[r]];

    const MatrixX M = crba(model, data, q);
    const VectorX nle = nonLinearEffects(model, data, q, v);
    const VectorX g = generalizedGravity(model, data, q);
    const VectorX tau = rnea(model, data, q, v, a);

    const double eM = relErr(M, M_mj), eb = relErr(nle, bias_mj), eg = relErr(g, g_mj), er = relErr(tau, rnea_mj);
    EXPECT_LE(eM, kTol) << c.name << " config " << n << ": M\nspindle\n" << M << "\nmujoco\n" << M_mj;
    EXPECT_LE(eb, kTol) << c.name << " config " << n << ": bias\nspindle " << nle.transpose() << "\nmujoco  "
                        << bias_mj.transpose();
    EXPECT_LE(eg, kTol) << c.name << " config " << n << ": gravity\nspindle " << g.transpose() << "\nmujoco  "
                        << g_mj.transpose();
    EXPECT_LE(er, kTol) << c.name << " config " << n << ": rnea\nspindle " << tau.transpose() << "\nmujoco  "
                        << rnea_mj.transpose();
    err_M = std::max(err_M, eM);
    err_bias = std::max(err_bias, eb);
    err_g = std::max(err_g, eg);
    err_rnea = std::max(err_rnea, er);
  }
  std::cout << "[mujoco " << c.name << "] " << copy.rewritten
            << " link inertias restated in principal axes (max change " << copy.max_rewrite_error << ")\n";
  std::cout << "[mujoco " << c.name << "] nv=" << model.nv << " configs=" << kConfigs << " max link-inertia import err "
            << err_import << "; max rel err: M " << err_M << ", bias " << err_bias << ", gravity " << err_g << ", rnea "
            << err_rnea << "\n";
  for (const std::string& n : copy.notes) RecordProperty("repair", n);
  RecordProperty("max_rel_err_M", std::to_string(err_M));
  RecordProperty("max_rel_err_bias", std::to_string(err_bias));
}

INSTANTIATE_TEST_SUITE_P(Models, MujocoCompare,
                         ::testing::Values(Case{"kuka_iiwa", "arc-opt-wbc/models/kuka/urdf/kuka_iiwa.urdf", 7},
                                           Case{"rh5_leg", "arc-opt-wbc/models/rh5/urdf/rh5_single_leg_hybrid.urdf",
                                                18},
                                           Case{"rh5_full", "arc-opt-wbc/models/rh5/urdf/rh5_hybrid.urdf", 77}),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
}  // namespace spindle::test
