// The URDF loader on well-formed files: the published KUKA iiwa, small hand-written files in
// tests/data/urdf/, and a published model with implausible inertia data.
// Test suites carry the prefix "io" so that `ctest -R io` selects them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"
#include "test_models.hpp"

namespace {

using namespace spindle;

const char* kKuka = "arc-opt-wbc/models/kuka/urdf/kuka_iiwa.urdf";
const char* kLeg = "dfki-hyrodyn/robot/leg/urdf/leg.urdf";

// ---------------------------------------------------------------------------------------------
// A deliberately simple text scan of a URDF, independent of the loader, to obtain the numbers the
// loader must reproduce. It relies on the attribute spelling used by the files it reads.

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The values of `<tag ... attribute="value"` in document order.
std::vector<std::string> scanAttribute(const std::string& text, const std::string& tag, const std::string& attribute) {
  std::vector<std::string> out;
  const std::regex re("<" + tag + "\\b[^>]*?\\b" + attribute + "\\s*=\\s*\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

/// The text of the element `<tag name="name" ...> ... </tag>`.
std::string scanElement(const std::string& text, const std::string& tag, const std::string& name) {
  const std::size_t begin = text.find("<" + tag + " name=\"" + name + "\"");
  if (begin == std::string::npos) return {};
  const std::size_t self_close = text.find("/>", begin), open_end = text.find('>', begin);
  if (self_close != std::string::npos && self_close + 1 == open_end) return text.substr(begin, open_end - begin + 1);
  const std::size_t end = text.find("</" + tag + ">", begin);
  return text.substr(begin, end - begin);
}

double scanNumber(const std::string& element, const std::string& tag, const std::string& attribute) {
  const std::vector<std::string> v = scanAttribute(element, tag, attribute);
  return v.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(v.front());
}

/// Names of the joints whose type is not "fixed", in document order.
std::vector<std::string> scanMovableJoints(const std::string& text) {
  std::vector<std::string> out;
  const std::regex re("<joint\\s+name=\"([^\"]*)\"\\s+type=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    if ((*it)[2] != "fixed") out.push_back((*it)[1]);
  return out;
}

double scanTotalMass(const std::string& text) {
  double m = 0.0;
  for (const std::string& v : scanAttribute(text, "mass", "value")) m += std::stod(v);
  return m;
}

/// The link that is nobody's child.
std::string scanRootLink(const std::string& text) {
  const std::vector<std::string> links = scanAttribute(text, "link", "name");
  const std::vector<std::string> children = scanAttribute(text, "child", "link");
  for (const std::string& l : links)
    if (std::find(children.begin(), children.end(), l) == children.end()) return l;
  return {};
}

bool contains(const std::vector<std::string>& v, const std::string& needle) {
  for (const std::string& s : v)
    if (s.find(needle) != std::string::npos) return true;
  return false;
}

// ---------------------------------------------------------------------------------------------
// KUKA iiwa

TEST(ioUrdfKuka, SizesAndMass) {
  const std::string path = test::modelPath(kKuka);
  const std::string text = readText(path);
  ASSERT_FALSE(text.empty()) << path;
  const Model m = loadUrdf(path);
  EXPECT_EQ(m.name, "kuka_iiwa");
  EXPECT_EQ(m.source_file, path);
  EXPECT_EQ(m.nq, 7);
  EXPECT_EQ(m.nv, 7);
  EXPECT_EQ(m.nbodies, 8);
  EXPECT_EQ(m.frames.size(), 9u);
  EXPECT_FALSE(m.floating_base);
  // The root link is welded to the world, so its mass does not enter the dynamics.
  const std::string root = scanRootLink(text);
  EXPECT_EQ(root, "kuka_lbr_l_link_0");
  const double root_mass = scanNumber(scanElement(text, "link", root), "mass", "value");
  const double total = scanTotalMass(text);
  EXPECT_NEAR(total, 22.5, 1e-12);
  EXPECT_NEAR(m.mass(), total - root_mass, 1e-12);
  EXPECT_NEAR(m.mass(), 17.5, 1e-12);
  EXPECT_TRUE(m.mimics.empty());
}

TEST(ioUrdfKuka, NamesInDocumentOrder) {
  const std::string path = test::modelPath(kKuka);
  const std::string text = readText(path);
  const Model m = loadUrdf(path);
  const std::vector<std::string> joints = scanMovableJoints(text);
  ASSERT_EQ(joints.size(), 7u);
  ASSERT_EQ(m.joint_name.size(), 8u);
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const int i = static_cast<int>(k) + 1;
    EXPECT_EQ(m.joint_name[i], joints[k]);
    EXPECT_EQ(m.jointIndex(joints[k]), i);
    EXPECT_EQ(m.idx_v[i], static_cast<int>(k));
    EXPECT_EQ(m.idx_q[i], static_cast<int>(k));
    EXPECT_EQ(m.parent[i], i - 1);
    EXPECT_EQ(m.joint_type[i], JointType::Revolute);
    // The body a joint moves is its child link.
    EXPECT_EQ(m.body_name[i], scanAttribute(scanElement(text, "joint", joints[k]), "child", "link").at(0));
  }
  EXPECT_EQ(m.velocityNames(), joints);
  const std::vector<std::string> links = scanAttribute(text, "link", "name");
  ASSERT_EQ(links.size(), m.frames.size());
  for (std::size_t k = 0; k < links.size(); ++k) {
    EXPECT_EQ(m.frames[k].name, links[k]);
    EXPECT_EQ(m.frameIndex(links[k]), static_cast<int>(k));
  }
  EXPECT_EQ(m.frames[m.frameIndex("kuka_lbr_l_link_0")].body, 0);
  EXPECT_EQ(m.frames[m.frameIndex("kuka_lbr_l_tcp")].body, m.bodyIndex("kuka_lbr_l_link_7"));
}

TEST(ioUrdfKuka, LimitsOfAJointEqualTheFile) {
  const std::string path = test::modelPath(kKuka);
  const std::string text = readText(path);
  const Model m = loadUrdf(path);
  for (const std::string joint : {"kuka_lbr_l_joint_3", "kuka_lbr_l_joint_7"}) {
    SCOPED_TRACE(joint);
    const std::string el = scanElement(text, "joint", joint);
    ASSERT_FALSE(el.empty());
    const JointLimits& lim = m.limits[m.jointIndex(joint)];
    EXPECT_DOUBLE_EQ(lim.lower, scanNumber(el, "limit", "lower"));
    EXPECT_DOUBLE_EQ(lim.upper, scanNumber(el, "limit", "upper"));
    EXPECT_DOUBLE_EQ(lim.velocity, scanNumber(el, "limit", "velocity"));
    EXPECT_DOUBLE_EQ(lim.effort, scanNumber(el, "limit", "effort"));
  }
  // The same numbers, as printed in the file.
  const JointLimits& l3 = m.limits[m.jointIndex("kuka_lbr_l_joint_3")];
  EXPECT_EQ(l3.lower, -2.94);
  EXPECT_EQ(l3.upper, 2.94);
  EXPECT_EQ(l3.velocity, 1.7453292519);
  EXPECT_EQ(l3.effort, 300.0);
}

TEST(ioUrdfKuka, JointPlacementAndAxisFromTheFile) {
  const Model m = loadUrdf(test::modelPath(kKuka));
  // kuka_lbr_l_joint_2: origin rpy="1.57079632679 0 3.14159265359" xyz="0 0 0.2025", axis z.
  const int i = m.jointIndex("kuka_lbr_l_joint_2");
  EXPECT_TRUE(m.joint_placement[i].isApprox(
      SE3(rotationFromRPY(1.57079632679, 0, 3.14159265359), Vector3(0, 0, 0.2025)), 1e-12));
  EXPECT_TRUE(m.axis[i].isApprox(Vector3::UnitZ()));
}

TEST(ioUrdfKuka, FloatingBase) {
  const std::string path = test::modelPath(kKuka);
  const std::string text = readText(path);
  const Model fixed = loadUrdf(path);
  UrdfOptions opt;
  opt.floating_base = true;
  const Model m = loadUrdf(path, opt);
  EXPECT_TRUE(m.floating_base);
  EXPECT_EQ(m.nq, fixed.nq + 7);
  EXPECT_EQ(m.nv, fixed.nv + 6);
  EXPECT_EQ(m.nbodies, fixed.nbodies + 1);
  EXPECT_EQ(m.frames.size(), fixed.frames.size());
  // The root link becomes body 1 on a free-flyer joint; the arm joints follow.
  EXPECT_EQ(m.body_name[1], "kuka_lbr_l_link_0");
  EXPECT_EQ(m.bodyIndex("kuka_lbr_l_link_0"), 1);
  EXPECT_EQ(m.parent[1], 0);
  EXPECT_EQ(m.joint_type[1], JointType::Floating);
  EXPECT_EQ(m.joint_name[1], "floating_base");
  EXPECT_EQ(m.joint_nq[1], 7);
  EXPECT_EQ(m.joint_nv[1], 6);
  EXPECT_EQ(m.frames[m.frameIndex("kuka_lbr_l_link_0")].body, 1);
  for (int i = 2; i < m.nbodies; ++i) {
    EXPECT_EQ(m.joint_name[i], fixed.joint_name[i - 1]);
    EXPECT_EQ(m.parent[i], i - 1);
    EXPECT_EQ(m.idx_q[i], 7 + fixed.idx_q[i - 1]);
    EXPECT_EQ(m.idx_v[i], 6 + fixed.idx_v[i - 1]);
  }
  // Now the root link's mass counts: the whole file.
  EXPECT_NEAR(m.mass(), scanTotalMass(text), 1e-12);
  const VectorX q0 = m.neutral();
  ASSERT_EQ(q0.size(), 14);
  EXPECT_EQ(q0[6], 1.0);
  EXPECT_EQ(q0.head<6>(), VectorX::Zero(6));

  opt.floating_joint_name = "root_joint";
  const Model named = loadUrdf(path, opt);
  EXPECT_EQ(named.joint_name[1], "root_joint");
  EXPECT_EQ(named.jointIndex("root_joint"), 1);
}

// ---------------------------------------------------------------------------------------------
// fixed_merge.urdf: base -(fixed)- pedestal -(shoulder, revolute y)- arm -(fixed, Rz 90°)- tool
// -(fixed)- tip.

TEST(ioUrdfFixedJoints, ChildInertiaFoldedIntoParent) {
  const Model m = loadUrdf(test::dataPath("urdf/fixed_merge.urdf"));
  ASSERT_EQ(m.nbodies, 2);
  EXPECT_EQ(m.nv, 1);
  EXPECT_EQ(m.body_name[1], "arm");
  EXPECT_EQ(m.joint_name[1], "shoulder");
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
  // pedestal is welded to the world; arm (2 kg) and tool (0.5 kg) form body 1.
  EXPECT_NEAR(m.mass(), 2.5, 1e-15);

  // Hand computation in the arm frame. arm: m = 2, c = (0.1, 0, 0), I_c = diag(0.01, 0.02, 0.03).
  // tool: frame at (0.4, 0, 0) rotated by Rz(90°), so its CoM (0, 0.05, 0) is at (0.35, 0, 0) and
  // its I_c = [0.001 0.0002 0; 0.0002 0.002 0; 0 0 0.003] becomes R I Rᵀ =
  // [0.002 -0.0002 0; -0.0002 0.001 0; 0 0 0.003].
  // Composite CoM: (2·0.1 + 0.5·0.35) / 2.5 = 0.15 on x.
  // Parallel axis about the arm origin, I_o = Σ R I_c Rᵀ + m (|c|² 1 − c cᵀ):
  //   arm  diag(0.01, 0.02 + 2·0.01, 0.03 + 2·0.01)          = diag(0.01, 0.04, 0.05)
  //   tool [0.002 -0.0002 0; -0.0002 0.001+0.06125 0; 0 0 0.003+0.06125]
  Matrix3 I_o;
  I_o << 0.012, -0.0002, 0.0, -0.0002, 0.10225, 0.0, 0.0, 0.0, 0.11425;
  const Inertia& Y = m.inertia[1];
  EXPECT_NEAR(Y.mass(), 2.5, 1e-15);
  EXPECT_TRUE(Y.com().isApprox(Vector3(0.15, 0.0, 0.0), 1e-12)) << Y.com().transpose();
  EXPECT_TRUE(Y.firstMoment().isApprox(Vector3(0.375, 0.0, 0.0), 1e-12));
  EXPECT_LT((Y.inertiaOrigin() - I_o).cwiseAbs().maxCoeff(), 1e-12) << Y.inertiaOrigin();
  // About the composite CoM: I_o − m (|c|² 1 − c cᵀ) with c = (0.15, 0, 0).
  Matrix3 I_c = I_o;
  I_c(1, 1) -= 2.5 * 0.0225;
  I_c(2, 2) -= 2.5 * 0.0225;
  EXPECT_LT((Y.inertiaCom() - I_c).cwiseAbs().maxCoeff(), 1e-12) << Y.inertiaCom();

  // The joint frame: pedestal at 0.2 above base, shoulder 0.3 above pedestal.
  EXPECT_TRUE(m.joint_placement[1].isApprox(SE3(Matrix3::Identity(), Vector3(0, 0, 0.5)), 1e-15));
  EXPECT_TRUE(m.axis[1].isApprox(Vector3::UnitY()));
  EXPECT_EQ(m.limits[1].lower, -1.0);
  EXPECT_EQ(m.limits[1].upper, 1.5);
  EXPECT_EQ(m.limits[1].effort, 10.0);
  EXPECT_EQ(m.limits[1].velocity, 2.0);
}

TEST(ioUrdfFixedJoints, EveryLinkIsAFrame) {
  const Model m = loadUrdf(test::dataPath("urdf/fixed_merge.urdf"));
  ASSERT_EQ(m.frames.size(), 5u);
  const std::vector<std::string> order = {"base", "pedestal", "arm", "tool", "tip"};
  for (std::size_t k = 0; k < order.size(); ++k) EXPECT_EQ(m.frames[k].name, order[k]);
  const Matrix3 Rz = rotationFromRPY(0, 0, std::numbers::pi / 2);
  struct Expected {
    const char* name;
    int body;
    SE3 placement;
  };
  const Expected expected[] = {
      {"base", 0, SE3()},
      {"pedestal", 0, SE3(Matrix3::Identity(), Vector3(0, 0, 0.2))},
      {"arm", 1, SE3()},
      {"tool", 1, SE3(Rz, Vector3(0.4, 0, 0))},
      {"tip", 1, SE3(Rz, Vector3(0.3, 0, 0))},  // (0.4, 0, 0) + Rz (0, 0.1, 0)
  };
  for (const Expected& e : expected) {
    SCOPED_TRACE(e.name);
    const std::optional<int> f = m.findFrame(e.name);
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(m.frames[*f].body, e.body);
    EXPECT_TRUE(m.frames[*f].placement.isApprox(e.placement, 1e-12))
        << m.frames[*f].placement.matrix() << "\nexpected\n"
        << e.placement.matrix();
  }
  EXPECT_FALSE(m.findFrame("arm_to_tool").has_value());  // joints are not frames
  EXPECT_THROW(m.frameIndex("nowhere"), ModelError);

  // The tip in the world at shoulder angle θ: Rot_y(θ) applied about the joint at (0, 0, 0.5).
  Data d(m);
  VectorX q(1);
  q << 0.7;
  forwardKinematics(m, d, q);
  updateFramePlacements(m, d);
  const SE3 tip = d.oMf[m.frameIndex("tip")];
  const Matrix3 Ry = Eigen::AngleAxisd(0.7, Vector3::UnitY()).toRotationMatrix();
  EXPECT_TRUE(tip.isApprox(SE3(Ry * Rz, Vector3(0, 0, 0.5) + Ry * Vector3(0.3, 0, 0)), 1e-12));
  EXPECT_TRUE(framePlacement(m, d, m.frameIndex("tip")).isApprox(tip, 1e-15));
}

TEST(ioUrdfFixedJoints, FloatingBaseFoldsIntoTheRoot) {
  UrdfOptions opt;
  opt.floating_base = true;
  const Model m = loadUrdf(test::dataPath("urdf/fixed_merge.urdf"), opt);
  ASSERT_EQ(m.nbodies, 3);
  EXPECT_EQ(m.body_name[1], "base");
  EXPECT_EQ(m.body_name[2], "arm");
  // The pedestal (3 kg, CoM 0.1 above its frame, 0.2 above base) now belongs to body 1.
  EXPECT_NEAR(m.inertia[1].mass(), 3.0, 1e-15);
  EXPECT_TRUE(m.inertia[1].com().isApprox(Vector3(0, 0, 0.3), 1e-12));
  EXPECT_NEAR(m.mass(), 5.5, 1e-14);
  EXPECT_EQ(m.frames[m.frameIndex("pedestal")].body, 1);
  EXPECT_EQ(m.frames[m.frameIndex("tip")].body, 2);
}

// ---------------------------------------------------------------------------------------------

TEST(ioUrdfJoints, ContinuousPrismaticAndMimic) {
  const Model m = loadUrdf(test::dataPath("urdf/continuous_mimic.urdf"));
  ASSERT_EQ(m.nv, 3);
  const int wheel = m.jointIndex("wheel");
  EXPECT_EQ(m.joint_type[wheel], JointType::Revolute);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(m.limits[wheel].lower, -inf);
  EXPECT_EQ(m.limits[wheel].upper, inf);
  EXPECT_EQ(m.limits[wheel].effort, 5.0);
  EXPECT_EQ(m.limits[wheel].velocity, 20.0);

  const int right = m.jointIndex("finger_right");
  EXPECT_EQ(m.joint_type[right], JointType::Prismatic);
  EXPECT_TRUE(m.axis[right].isApprox(Vector3(0, -1, 0)));
  EXPECT_EQ(m.limits[right].lower, 0.0);
  EXPECT_EQ(m.limits[right].upper, 0.04);

  ASSERT_EQ(m.mimics.size(), 1u);
  EXPECT_EQ(m.mimics[0].joint, "finger_right");
  EXPECT_EQ(m.mimics[0].source, "finger_left");
  EXPECT_EQ(m.mimics[0].multiplier, -2.0);
  EXPECT_EQ(m.mimics[0].offset, 0.01);
  // Mimic joints stay independent coordinates of the tree.
  EXPECT_EQ(m.velocityNames(), (std::vector<std::string>{"wheel", "finger_left", "finger_right"}));
}

TEST(ioUrdfJoints, ChildListedBeforeParent) {
  const Model m = loadUrdf(test::dataPath("urdf/child_before_parent.urdf"));
  ASSERT_EQ(m.nbodies, 5);
  // Regular numbering: every parent has a smaller index. Among the joints whose parent is placed,
  // the earliest in the document comes first.
  EXPECT_EQ(m.joint_name, (std::vector<std::string>{"", "j1", "j2", "j3", "j1b"}));
  EXPECT_EQ(m.body_name, (std::vector<std::string>{"base", "l1", "l2", "l3", "l1b"}));
  EXPECT_EQ(m.parent, (std::vector<int>{-1, 0, 1, 2, 1}));
  for (int i = 1; i < m.nbodies; ++i) EXPECT_LT(m.parent[i], i);
  EXPECT_TRUE(m.axis[m.jointIndex("j3")].isApprox(Vector3::UnitX()));
  EXPECT_TRUE(m.joint_placement[m.jointIndex("j2")].p.isApprox(Vector3(0, 0, 0.2)));
  // Frames stay in document order of the links.
  EXPECT_EQ(m.frames[0].name, "l3");
  EXPECT_EQ(m.frames[4].name, "base");
  EXPECT_EQ(m.frames[0].body, m.bodyIndex("l3"));
  EXPECT_NEAR(m.mass(), 4.0, 1e-15);
}

TEST(ioUrdfString, LoadsFromAString) {
  const std::string xml = readText(test::dataPath("urdf/fixed_merge.urdf"));
  const Model m = loadUrdfString(xml, "inline.urdf");
  EXPECT_EQ(m.source_file, "inline.urdf");
  EXPECT_EQ(m.nv, 1);
  EXPECT_NEAR(m.mass(), 2.5, 1e-15);
  EXPECT_EQ(loadUrdfString(xml).source_file, "<string>");
}

// ---------------------------------------------------------------------------------------------
// Published but implausible data: leg.urdf gives LLAnkle_E11_Link a rotational inertia with only
// iyz = 0.001 non-zero (eigenvalues −0.001, 0, 0.001: indefinite).

TEST(ioUrdfImplausible, IndefiniteInertiaLoadsWithAWarning) {
  const std::string path = test::modelPath(kLeg);
  const Model m = loadUrdf(path);
  EXPECT_GT(m.nv, 0);
  ASSERT_FALSE(m.warnings.empty());
  EXPECT_TRUE(contains(m.warnings, "LLAnkle_E11_Link")) << ::testing::PrintToString(m.warnings);
  for (const std::string& w : m.warnings)
    if (w.find("LLAnkle_E11_Link") != std::string::npos) {
      EXPECT_NE(w.find("indefinite"), std::string::npos) << w;
    }
}

TEST(ioUrdfImplausible, StrictModeThrowsNamingTheLink) {
  const std::string path = test::modelPath(kLeg);
  UrdfOptions opt;
  opt.strict = true;
  try {
    loadUrdf(path, opt);
    FAIL() << "strict mode accepted " << path;
  } catch (const ModelError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("LLAnkle_E11_Link"), std::string::npos) << what;
    EXPECT_EQ(e.file(), path);
  }
}

TEST(ioUrdfImplausible, StrictModeAcceptsPlausibleFiles) {
  UrdfOptions opt;
  opt.strict = true;
  EXPECT_NO_THROW(loadUrdf(test::dataPath("urdf/fixed_merge.urdf"), opt));
  EXPECT_NO_THROW(loadUrdf(test::dataPath("urdf/continuous_mimic.urdf"), opt));
}

}  // namespace
