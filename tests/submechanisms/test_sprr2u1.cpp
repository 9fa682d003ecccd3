// The analytical RH5 ankle 2-SPRR+1U: agreement with a NUMERICAL module of the published module
// URDFs, finite differences, the forward map u → y, the book's numbers on the Table 4.1 geometry
// (chapter 4.2) and workspace errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "../algorithms/fd.hpp"
#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/registry.hpp"
#include "spindle/submechanisms/sprr2u1.hpp"
#include "test_models.hpp"

using namespace spindle;

namespace {

using Vector2 = Eigen::Vector2d;
using Matrix2 = Eigen::Matrix2d;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

double wrap(double a) { return std::remainder(a, 2.0 * kPi); }

// The module as the RH5 submechanism file lists it (rh5_hybrid.yml), for side "LL" or "LR".
ModuleSpec ankleSpec(const std::string& side) {
  ModuleSpec spec;
  spec.name = "rh5_ankle";
  spec.type = "2SPRR+1U";
  spec.contextual_name = side == "LL" ? "left_ankle_joint" : "right_ankle_joint";
  spec.file_path = test::modelPath("arc-opt-wbc/models/rh5/hyrodyn/" + side + "Ankle.urdf");
  const std::string p = side + "Ankle";
  spec.jointnames = spec.spanning_tree = {p + "Roll", p + "Pitch", p + "_E11", p + "_E21", p + "_B11",
                                          p + "_B12", p + "_Act1", p + "_B21", p + "_B22", p + "_Act2"};
  spec.independent = {p + "Roll", p + "Pitch"};
  spec.active = {p + "_Act1", p + "_Act2"};
  return spec;
}

std::shared_ptr<const Sprr2u1Module> makeAnkle(const ModuleSpec& spec) {
  auto m = std::dynamic_pointer_cast<const Sprr2u1Module>(createSubmechanism(spec, "test.yml"));
  if (!m) throw std::runtime_error("the registry did not build a Sprr2u1Module for " + spec.type);
  return m;
}

// The NUMERICAL twin of an ankle spec. The tree models each S joint as two revolutes, so the
// rod cannot spin about its axis; the cut joint at the rod end (Act_i link → E_i1 link, see
// models/dfki-hyrodyn/analysis/loop_check_output.txt) is therefore a universal joint: rod spin
// (the Act link's z axis) and the revolute of the offset link, whose axis τ is the tangent of the
// rod end's circle about the E axis made perpendicular to the rod. Its constrained rotation is
// c = τ × z (in the Act frame), with the three translations: 4 rows per leg, rank K = 8, mobility
// 10 − 8 = 2.
ModuleSpec universalCutTwin(const ModuleSpec& ankle) {
  ModuleSpec spec = ankle;
  spec.type = "NUMERICAL";
  const Model model = loadUrdf(ankle.file_path);
  Data data(model);
  forwardKinematics(model, data, model.neutral());
  for (int i = 0; i < 2; ++i) {
    const int act = model.jointIndex(ankle.active[i]);
    const int e = model.jointIndex(ankle.spanning_tree[2 + i]);  // E11, E21
    const std::string e_link = model.body_name[e];
    const SE3& A0 = data.oMi[act];
    const SE3& E0 = data.oMi[e];
    const Vector3 n = E0.R * model.axis[e];
    const Vector3 k0 = A0.p;
    const Vector3 centre = E0.p + n * n.dot(k0 - E0.p);
    const Vector3 t0 = n.cross((k0 - centre).normalized());
    const Vector3 z = A0.R * model.axis[act];
    const Vector3 tau = (t0 - t0.dot(z) * z).normalized();
    LoopConstraintSpec cut;
    cut.cut_joint = ankle.active[i] + "_rod_end";
    cut.predecessor_body = model.body_name[act];
    cut.successor_body = e_link;
    ConstraintAxis rx;
    rx.name = "rotation about tau x z";
    rx.axis.head<3>() = A0.R.transpose() * tau.cross(z);
    cut.axes.push_back(rx);
    for (int k = 0; k < 3; ++k) {
      ConstraintAxis t;
      t.name = std::string("translation ") + "xyz"[k];
      t.axis[3 + k] = 1.0;
      cut.axes.push_back(t);
    }
    spec.loop_constraints.push_back(cut);
  }
  return spec;
}

// Random (roll, pitch) inside the URDF joint limits.
struct LimitSampler {
  explicit LimitSampler(const ModuleSpec& spec) {
    const Model model = loadUrdf(spec.file_path);
    for (int j = 0; j < 2; ++j) {
      const JointLimits& l = model.limits[model.jointIndex(spec.independent[j])];
      lo[j] = l.lower;
      hi[j] = l.upper;
    }
  }
  Vector2 operator()(std::mt19937& rng) const {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    return {lo[0] + (hi[0] - lo[0]) * u(rng), lo[1] + (hi[1] - lo[1]) * u(rng)};
  }
  double lo[2], hi[2];
};

double maxAbs(const MatrixX& a) { return a.cwiseAbs().maxCoeff(); }

class Rh5Ankle : public ::testing::TestWithParam<const char*> {};

// ---------------------------------------------------------------------------------------------
// 1. Against the NUMERICAL module of the same URDF.

TEST_P(Rh5Ankle, AgreesWithNumericalUniversalCut) {
  const ModuleSpec spec = ankleSpec(GetParam());
  const auto ankle = makeAnkle(spec);
  EXPECT_EQ(ankle->typeName(), "2-SPRR+1U");
  EXPECT_EQ(ankle->loops(), 2);
  EXPECT_EQ(ankle->n(), 10);
  EXPECT_EQ(ankle->m(), 2);
  EXPECT_EQ(ankle->p(), 2);

  const NumericalModule numerical(universalCutTwin(spec), "test.yml");
  EXPECT_EQ(numerical.constraintRows(), 8);
  EXPECT_TRUE(numerical.notes().empty()) << "K_d loses rank: " << numerical.notes().front();

  ModuleState sa = ankle->createState(), sn = numerical.createState();
  EXPECT_LT(maxAbs(sa.q), 1e-12) << "the URDF's q = 0 is the reference configuration";
  const LimitSampler sample(spec);
  std::mt19937 rng(7);
  double eq = 0.0, eG = 0.0, eg = 0.0;
  for (int it = 0; it < 200; ++it) {
    const VectorX y = sample(rng);
    const VectorX yd = test::randomVector(2, rng) * 2.0;
    ankle->closure(y, yd, sa);
    numerical.closure(y, yd, sn);
    eq = std::max(eq, maxAbs(sa.q - sn.q));
    eG = std::max(eG, maxAbs(sa.G - sn.G));
    eg = std::max(eg, maxAbs(sa.g - sn.g));
    EXPECT_EQ(maxAbs(sa.Gu - sa.G(ankle->activeIndex(), Eigen::all)), 0.0);
  }
  EXPECT_LT(eq, 1e-10);
  EXPECT_LT(eG, 1e-10);
  EXPECT_LT(eg, 1e-10);
  RecordProperty("max_err_q", std::to_string(eq));
  RecordProperty("max_err_G", std::to_string(eG));
  RecordProperty("max_err_g", std::to_string(eg));
  std::printf("[ %s ] vs NUMERICAL: max |dq| = %.2e, |dG| = %.2e, |dg| = %.2e\n", GetParam(), eq, eG, eg);
}

// ---------------------------------------------------------------------------------------------
// 2. Finite differences, the loop residual, the forward map.

TEST_P(Rh5Ankle, DerivativesMatchFiniteDifferences) {
  const ModuleSpec spec = ankleSpec(GetParam());
  const auto ankle = makeAnkle(spec);
  ModuleState s = ankle->createState();
  const LimitSampler sample(spec);
  std::mt19937 rng(11);
  double eG = 0.0, eg = 0.0;
  const VectorX zero = VectorX::Zero(2);
  for (int it = 0; it < 50; ++it) {
    const VectorX y = sample(rng) * 0.95;
    const VectorX yd = test::randomVector(2, rng);
    ankle->closure(y, yd, s);
    const MatrixX G = s.G;
    const VectorX g = s.g;
    for (int j = 0; j < 2; ++j) {
      const VectorX fd = test::centralDifference([&](double h) {
        ModuleState t = ankle->createState();
        VectorX yh = y;
        yh[j] += h;
        ankle->closure(yh, zero, t);
        return VectorX(t.q);
      });
      eG = std::max(eG, maxAbs(fd - G.col(j)));
    }
    const VectorX fd_g = test::centralDifference([&](double h) {
      ModuleState t = ankle->createState();
      ankle->closure(VectorX(y + h * yd), zero, t);
      return VectorX(t.G * yd);
    });
    eg = std::max(eg, maxAbs(fd_g - g));
  }
  EXPECT_LT(eG, 1e-9);
  EXPECT_LT(eg, 1e-8);
  std::printf("[ %s ] vs finite differences: max |dG| = %.2e, |dg| = %.2e\n", GetParam(), eG, eg);
}

TEST_P(Rh5Ankle, ClosesTheNumericalLoops) {
  const ModuleSpec spec = ankleSpec(GetParam());
  const auto ankle = makeAnkle(spec);
  const NumericalModule numerical(universalCutTwin(spec), "test.yml");
  ModuleState s = ankle->createState();
  const LimitSampler sample(spec);
  std::mt19937 rng(13);
  double worst = 0.0;
  for (int it = 0; it < 200; ++it) {
    ankle->closure(sample(rng), VectorX::Zero(2), s);
    worst = std::max(worst, maxAbs(numerical.residual(s.q)));
  }
  EXPECT_LT(worst, 1e-12);
  std::printf("[ %s ] residual of the NUMERICAL cut joints at gamma(y): %.2e\n", GetParam(), worst);
}

TEST_P(Rh5Ankle, ForwardMapRoundTrip) {
  const ModuleSpec spec = ankleSpec(GetParam());
  const auto ankle = makeAnkle(spec);
  ModuleState s = ankle->createState();
  const LimitSampler sample(spec);
  std::mt19937 rng(17);
  double ey = 0.0, eu = 0.0;
  for (int it = 0; it < 200; ++it) {
    const Vector2 y = sample(rng);
    const Vector2 u = ankle->actuated(y);
    // Warm start a little away from the answer, as from the previous control step.
    ankle->closure(VectorX(y + 0.05 * Vector2(test::randomVector(2, rng))), VectorX::Zero(2), s);
    ankle->independentFromActuated(u, s);
    ey = std::max(ey, maxAbs(s.y - y));
    eu = std::max(eu, maxAbs(ankle->actuated(s.y) - u));
    EXPECT_LT(maxAbs(s.q(ankle->activeIndex()) - u), 1e-12);
  }
  EXPECT_LT(ey, 1e-10);
  EXPECT_LT(eu, 1e-12);
  std::printf("[ %s ] u -> y -> u: max |dy| = %.2e rad, |du| = %.2e m\n", GetParam(), ey, eu);
}

TEST_P(Rh5Ankle, ActuatorJacobianIsTheRowsOfG) {
  const ModuleSpec spec = ankleSpec(GetParam());
  const auto ankle = makeAnkle(spec);
  ModuleState s = ankle->createState();
  std::mt19937 rng(19);
  const LimitSampler sample(spec);
  for (int it = 0; it < 20; ++it) {
    const Vector2 y = sample(rng);
    ankle->closure(y, VectorX::Zero(2), s);
    EXPECT_LT(maxAbs(ankle->actuatorJacobian(y) - s.Gu), 1e-14);
    EXPECT_LT(maxAbs(ankle->actuated(y) - s.q(ankle->activeIndex())), 1e-15);
  }
}

// ---------------------------------------------------------------------------------------------
// 4. Workspace errors leave the state alone.

TEST_P(Rh5Ankle, OutOfWorkspaceThrowsAndKeepsTheState) {
  const ModuleSpec spec = ankleSpec(GetParam());
  const auto ankle = makeAnkle(spec);
  ModuleState s = ankle->createState();
  const Vector2 y0(0.2, -0.3);
  ankle->closure(y0, Vector2(0.5, 0.1), s);
  const VectorX y = s.y, q = s.q, g = s.g;
  const MatrixX G = s.G;
  const auto unchanged = [&] { return s.y == y && s.q == q && s.G == G && s.g == g; };

  for (const Vector2& u : {Vector2(0.5, 0.5), Vector2(-0.5, 0.0), Vector2(0.06, -0.06), Vector2(std::nan(""), 0.0)}) {
    try {
      ankle->independentFromActuated(u, s);
      ADD_FAILURE() << "u = " << u.transpose() << " should be outside the workspace";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find(spec.label()), std::string::npos) << e.what();
    }
    EXPECT_TRUE(unchanged());
  }
  EXPECT_THROW(ankle->closure(Vector2(std::nan(""), 0.0), Vector2::Zero(), s), NumericalError);
  EXPECT_TRUE(unchanged());

  // A valid call still works, from the untouched warm start.
  const Vector2 y1(-0.1, 0.4);
  ankle->independentFromActuated(ankle->actuated(y1), s);
  EXPECT_LT(maxAbs(s.y - y1), 1e-10);
}

TEST_P(Rh5Ankle, RolesComeFromTheTreeNotFromTheListOrder) {
  // Another valid enumeration (parents before children), pitch listed first, legs swapped.
  const ModuleSpec spec = ankleSpec(GetParam());
  ModuleSpec other = spec;
  const std::string p = std::string(GetParam()) + "Ankle";
  other.spanning_tree = {p + "_B21",  p + "Roll", p + "_B22", p + "Pitch", p + "_E21",
                         p + "_Act2", p + "_B11", p + "_E11", p + "_B12",  p + "_Act1"};
  other.independent = {p + "Pitch", p + "Roll"};
  other.active = {p + "_Act2", p + "_Act1"};
  const auto a = makeAnkle(spec), b = makeAnkle(other);
  ModuleState sa = a->createState(), sb = b->createState();
  const Vector2 y(0.3, -0.4), yd(0.7, -1.1);
  a->closure(y, yd, sa);
  b->closure(Vector2(y[1], y[0]), Vector2(yd[1], yd[0]), sb);
  for (int i = 0; i < 10; ++i) {
    const int j =
        static_cast<int>(std::find(other.spanning_tree.begin(), other.spanning_tree.end(), spec.spanning_tree[i]) -
                         other.spanning_tree.begin());
    EXPECT_NEAR(sa.q[i], sb.q[j], 1e-15) << spec.spanning_tree[i];
    EXPECT_NEAR(sa.g[i], sb.g[j], 1e-13) << spec.spanning_tree[i];
    EXPECT_NEAR(sa.G(i, 0), sb.G(j, 1), 1e-14) << spec.spanning_tree[i];
    EXPECT_NEAR(sa.G(i, 1), sb.G(j, 0), 1e-14) << spec.spanning_tree[i];
  }
  EXPECT_LT(maxAbs(sa.Gu.row(0) - sb.Gu.row(1).reverse()), 1e-14);
}

INSTANTIATE_TEST_SUITE_P(LeftAndRight, Rh5Ankle, ::testing::Values("LL", "LR"));

TEST(Sprr2u1Module, RejectsTreesThatAreNotA2Sprr1U) {
  const ModuleSpec good = ankleSpec("LL");
  const auto expectModelError = [&](ModuleSpec spec, const std::string& reason) {
    try {
      makeAnkle(spec);
      ADD_FAILURE() << "expected ModelError containing '" << reason << "'";
    } catch (const ModelError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(reason), std::string::npos) << msg;
      EXPECT_NE(msg.find(spec.label()), std::string::npos) << msg;
    }
  };
  ModuleSpec s = good;
  s.active = {"LLAnkle_E11", "LLAnkle_E21"};
  expectModelError(s, "is not the rod of a leg");
  s = good;
  s.independent = {"LLAnkle_B11", "LLAnkle_B12"};
  expectModelError(s, "is not a revolute leaf E_i");
  s = good;
  s.independent = {"LLAnkleRoll", "LLAnkle_E11"};
  expectModelError(s, "must form a chain from the root link");
  s = good;
  s.spanning_tree.pop_back();
  expectModelError(s, "10 spanning-tree joints");
  s = good;
  s.file_path.clear();
  expectModelError(s, "needs a file_path");
  // The knee's lambda module is no ankle; the error names the URDF.
  s = good;
  s.file_path = test::modelPath("arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf");
  EXPECT_THROW(makeAnkle(s), ModelError);
}

// ---------------------------------------------------------------------------------------------
// 3. The book's numbers on the Table 4.1 geometry (mm in the book, m here).

struct Table41 {
  std::string file;
  ModuleSpec spec;
};

std::string inertial() {
  return R"(<inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>)";
}

std::string triple(const Vector3& v) {
  std::ostringstream o;
  o.precision(17);
  o << v.x() << " " << v.y() << " " << v.z();
  return o.str();
}

// URDF rpy (R = Rz(yaw) Ry(pitch) Rx(roll)) of a rotation matrix.
Vector3 rpyOf(const Matrix3& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(-R(2, 0)), std::atan2(R(1, 0), R(0, 0))};
}

// Base = shank, foot on a U at the origin (roll about x, pitch about the rolled y); at the zero
// pose the foot frame is the shank frame. Leg i: S at s_i as revolutes about x and y of a frame
// whose z points along the rod, the rod end at the nearest point k_i of the circle (eq. 4.3) about
// the foot's x axis through f_i.
const Table41& table41() {
  static const Table41 t = [] {
    const double mm = 1e-3, r = 30 * mm;
    const Vector3 s[2] = {Vector3(-22.30, 25, 291.27) * mm, Vector3(-22.30, -25, 291.27) * mm};
    const Vector3 f[2] = {Vector3(-70, 40, 0) * mm, Vector3(-70, -40, 0) * mm};
    const Vector3 n = Vector3::UnitX();
    const std::string lim = R"(<limit lower="-3.14" upper="3.14" effort="1" velocity="1"/>)";
    std::ostringstream x;
    x.precision(17);
    x << "<robot name=\"table_4_1_ankle\">\n";
    for (const char* l :
         {"Shank", "Cross", "Foot", "E1", "E2", "Ball1", "Cylinder1", "Rod1", "Ball2", "Cylinder2", "Rod2"})
      x << "<link name=\"" << l << "\">" << inertial() << "</link>\n";
    const auto joint = [&](const std::string& name, const char* type, const std::string& parent,
                           const std::string& child, const Vector3& xyz, const Vector3& rpy, const char* axis) {
      x << "<joint name=\"" << name << "\" type=\"" << type << "\"><origin xyz=\"" << triple(xyz) << "\" rpy=\""
        << triple(rpy) << "\"/><parent link=\"" << parent << "\"/><child link=\"" << child << "\"/><axis xyz=\"" << axis
        << "\"/>" << lim << "</joint>\n";
    };
    const Vector3 zero = Vector3::Zero();
    joint("Roll", "revolute", "Shank", "Cross", zero, zero, "1 0 0");
    joint("Pitch", "revolute", "Cross", "Foot", zero, zero, "0 1 0");
    for (int i = 0; i < 2; ++i) {
      const std::string L = std::to_string(i + 1);
      const Vector3 delta = s[i] - f[i];
      const Vector3 k = f[i] + r * (delta - n.dot(delta) * n).normalized();  // eq. 4.3
      const Vector3 z = (k - s[i]).normalized(), xb = Vector3::UnitY().cross(z).normalized();
      Matrix3 R;
      R << xb, z.cross(xb), z;
      joint("E" + L, "revolute", "Foot", "E" + L, f[i], zero, "1 0 0");
      joint("B" + L + "1", "revolute", "Shank", "Ball" + L, s[i], rpyOf(R), "1 0 0");
      joint("B" + L + "2", "revolute", "Ball" + L, "Cylinder" + L, zero, zero, "0 1 0");
      joint("Act" + L, "prismatic", "Cylinder" + L, "Rod" + L, Vector3(0, 0, (k - s[i]).norm()), zero, "0 0 1");
    }
    x << "</robot>\n";
    Table41 out;
    out.file = test::writeTempFile("sprr2u1_table_4_1.urdf", x.str());
    out.spec.name = "table_4_1_ankle";
    out.spec.type = "2-SPRR+1U";
    out.spec.file_path = out.file;
    out.spec.spanning_tree = {"Roll", "Pitch", "E1", "E2", "B11", "B12", "Act1", "B21", "B22", "Act2"};
    out.spec.independent = {"Roll", "Pitch"};
    out.spec.active = {"Act1", "Act2"};
    return out;
  }();
  return t;
}

Vector2 degrees(double roll, double pitch) { return {roll * kDeg, pitch * kDeg}; }

TEST(Sprr2u1Book, ZeroPoseOffsetPoints) {
  // §2.2.7: k_1,2 = (−70, ±38.45709, 29.96030) mm, as eq. 4.3 placed them in the fixture.
  const Model model = loadUrdf(table41().file);
  Data data(model);
  forwardKinematics(model, data, model.neutral());
  EXPECT_LT((data.oMi[model.bodyIndex("Rod1")].p * 1e3 - Vector3(-70, 38.45709, 29.96030)).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((data.oMi[model.bodyIndex("Rod2")].p * 1e3 - Vector3(-70, -38.45709, 29.96030)).cwiseAbs().maxCoeff(),
            1e-5);
}

TEST(Sprr2u1Book, InverseKinematicsTable) {
  const auto ankle = makeAnkle(table41().spec);
  // §2.2.7: (θ, φ) [°] → (d1, d2) [mm], the book's rounding (4 decimals).
  const struct {
    double roll, pitch, d1, d2;
  } rows[] = {{0, 0, 265.9683, 265.9683},     {10, 0, 259.1164, 272.7662},  {-10, 0, 272.7662, 259.1164},
              {0, 20, 241.8470, 241.8470},    {0, -20, 292.3521, 292.3521}, {20, 30, 219.5945, 247.6963},
              {-30, -40, 329.2203, 291.6134}, {0, 45, 221.0697, 221.0697},  {0, -51.5, 330.7111, 330.7111},
              {57, 0, 232.6849, 298.6664}};
  for (const auto& row : rows) {
    const Vector2 d = ankle->rodLengths(degrees(row.roll, row.pitch)) * 1e3;
    EXPECT_NEAR(d[0], row.d1, 6e-5) << row.roll << "°, " << row.pitch << "°";
    EXPECT_NEAR(d[1], row.d2, 6e-5) << row.roll << "°, " << row.pitch << "°";
  }
  // The actuator coordinates are the lengths less the zero-pose length.
  const Vector2 y = degrees(20, 30);
  EXPECT_LT(maxAbs(ankle->actuated(y) - (ankle->rodLengths(y) - ankle->rodLengths(Vector2::Zero()))), 1e-15);
}

TEST(Sprr2u1Book, JacobianAndDexterity) {
  const auto ankle = makeAnkle(table41().spec);
  // §2.2.7: A = ∂d/∂(θ, φ) [mm/rad], J = A⁻¹ [rad/mm], c(J(0,0)) = 0.53002.
  const auto expectA = [&](double roll, double pitch, const Matrix2& expected) {
    const Matrix2 A = ankle->actuatorJacobian(degrees(roll, pitch)) * 1e3;
    EXPECT_LT(maxAbs(A - expected), 6e-5) << roll << "°, " << pitch << "°:\n" << A;
  };
  expectA(0, 0, (Matrix2() << -39.29937, -74.14712, 39.29937, -74.14712).finished());
  expectA(0, 20, (Matrix2() << -40.7563, -62.0801, 40.7563, -62.0801).finished());
  expectA(20, 0, (Matrix2() << -37.4812, -71.0016, 36.4481, -68.5221).finished());
  expectA(20, 30, (Matrix2() << -27.9423, -50.2502, 48.2522, -48.5329).finished());
  const Matrix2 J = (ankle->actuatorJacobian(Vector2::Zero()) * 1e3).inverse();
  EXPECT_LT(maxAbs(J - (Matrix2() << -0.0127228, 0.0127228, -0.0067433, -0.0067433).finished()), 6e-8);
  EXPECT_NEAR(ankle->inverseConditionNumber(Vector2::Zero()), 0.53002, 5e-6);
  // The pure-pitch actuation singularity nearest to zero, φ = 62.600°: det A changes sign there.
  EXPECT_LT(ankle->actuatorJacobian(degrees(0, 62.59)).determinant() *
                ankle->actuatorJacobian(degrees(0, 62.61)).determinant(),
            0.0);
  EXPECT_LT(ankle->inverseConditionNumber(degrees(0, 62.600)), 1e-3);
}

TEST(Sprr2u1Book, StrokeLimitedPitchRange) {
  const auto ankle = makeAnkle(table41().spec);
  // §2.2.7: with d ∈ [221, 331] mm only, pure pitch spans −51.76°…45.13° (two decimals).
  const auto pitchAt = [&](double d_mm, double lo, double hi) {  // bisection on the monotone d(0, φ)
    const double f_lo = ankle->rodLengths(degrees(0, lo))[0] * 1e3 - d_mm;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      ((ankle->rodLengths(degrees(0, mid))[0] * 1e3 - d_mm) * f_lo > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  EXPECT_NEAR(pitchAt(221.0, 30.0, 60.0), 45.13, 0.01);
  EXPECT_NEAR(pitchAt(331.0, -60.0, -40.0), -51.76, 0.01);
  std::printf("stroke-limited pure pitch: %.4f° … %.4f°\n", pitchAt(331.0, -60.0, -40.0), pitchAt(221.0, 30.0, 60.0));
}

TEST(Sprr2u1Book, SixRealForwardSolutions) {
  const auto ankle = makeAnkle(table41().spec);
  const Vector2 L0 = ankle->rodLengths(Vector2::Zero());
  const Vector2 u = Vector2(0.221, 0.2283) - L0;
  const std::vector<Vector2> all = ankle->forwardSolutions(u);
  // §2.2.7: exactly six real assembly modes, [°].
  const Vector2 expected[] = {{5.0327, 39.2843},    {5.0958, 131.9197},    {172.3190, -92.9475},
                              {172.3258, -78.3097}, {175.3227, -116.2978}, {175.3010, -54.9134}};
  ASSERT_EQ(all.size(), 6u);
  for (const Vector2& e : expected) {
    double best = 1e9;
    for (const Vector2& y : all)
      best = std::min(best, std::max(std::abs(wrap(y[0] - e[0] * kDeg)), std::abs(wrap(y[1] - e[1] * kDeg))));
    EXPECT_LT(best / kDeg, 1e-4) << "solution " << e.transpose() << "° not found";
  }
  for (const Vector2& y : all) EXPECT_LT(maxAbs(ankle->actuated(y) - u), 1e-12);
  // The physical one comes first (nearest to the zero pose), and Newton from 0 finds it.
  EXPECT_LT((all.front() / kDeg - expected[0]).cwiseAbs().maxCoeff(), 1e-4);
  ModuleState s = ankle->createState();
  ankle->independentFromActuated(u, s);
  EXPECT_LT((Vector2(s.y) / kDeg - expected[0]).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Sprr2u1Book, ForwardRoundTrips) {
  const auto ankle = makeAnkle(table41().spec);
  const Vector2 L0 = ankle->rodLengths(Vector2::Zero());
  // §2.2.7, Newton from 0: (d1, d2) [mm] → (θ, φ) [°].
  const struct {
    double d1, d2, roll, pitch;
  } rows[] = {{241.8470, 241.8470, 0, 20},
              {259.1164, 272.7662, 10, 0},
              {219.5945, 247.6963, 20, 30},
              {329.2203, 291.6134, -30, -40},
              {300, 250, -39.80478, -9.21918}};
  for (const auto& row : rows) {
    ModuleState s = ankle->createState();
    ankle->independentFromActuated(Vector2(row.d1, row.d2) * 1e-3 - L0, s);
    EXPECT_NEAR(s.y[0] / kDeg, row.roll, 2e-4) << row.d1 << ", " << row.d2;
    EXPECT_NEAR(s.y[1] / kDeg, row.pitch, 2e-4) << row.d1 << ", " << row.d2;
  }
}

TEST(Sprr2u1Book, AgreesWithNumericalOnTheBookGeometry) {
  // The Table 4.1 fixture has the book's exact geometry (the rod ⊥ the circle's tangent, τ = t).
  const ModuleSpec& spec = table41().spec;
  const auto ankle = makeAnkle(spec);
  const NumericalModule numerical(universalCutTwin(spec), "test.yml");
  ModuleState sa = ankle->createState(), sn = numerical.createState();
  std::mt19937 rng(23);
  double worst = 0.0;
  for (int it = 0; it < 100; ++it) {
    const VectorX y = test::randomVector(2, rng) * 0.8;
    const VectorX yd = test::randomVector(2, rng);
    ankle->closure(y, yd, sa);
    numerical.closure(y, yd, sn);
    worst = std::max({worst, maxAbs(sa.q - sn.q), maxAbs(sa.G - sn.G), maxAbs(sa.g - sn.g)});
  }
  EXPECT_LT(worst, 1e-10);
}

}  // namespace

namespace {

TEST(Sprr2u1Book, Table42SolutionCountHistogram) {
  // Book Table 4.2: the number of real assembly modes (nearest-point branch) over the actuator
  // space [221, 331]² mm. 2601 = 51² poses means a 2.2 mm grid (the text's "6 mm" is a misprint);
  // on it the book counts 0: 4.77 %, 2: 10.30 %, 4: 82.51 %, 6: 2.42 %, 8: 0 %, i.e. 124, 268,
  // 2146, 63 and 0 poses.
  const auto ankle = makeAnkle(table41().spec);
  const Vector2 L0 = ankle->rodLengths(Vector2::Zero());
  std::array<int, 9> count{};
  int odd = 0;
  for (int i = 0; i <= 50; ++i) {
    for (int j = 0; j <= 50; ++j) {
      const Vector2 d(0.221 + 0.0022 * i, 0.221 + 0.0022 * j);
      const std::vector<Vector2> all = ankle->forwardSolutions(d - L0);
      for (const Vector2& y : all) ASSERT_LT(maxAbs(ankle->rodLengths(y) - d), 1e-11);
      if (all.size() % 2 == 1 || all.size() > 8) {
        ++odd;
      } else {
        ++count[all.size()];
      }
    }
  }
  std::printf("Table 4.2: 0: %d, 2: %d, 4: %d, 6: %d, 8: %d, odd or > 8: %d\n", count[0], count[2], count[4], count[6],
              count[8], odd);
  EXPECT_EQ(count[0], 124);
  EXPECT_EQ(count[2], 268);
  EXPECT_EQ(count[4], 2146);
  EXPECT_EQ(count[6], 63);
  EXPECT_EQ(count[8], 0);
  EXPECT_EQ(odd, 0);
}

}  // namespace
