// The ACTIVE ANKLE 3-R[2-SS] (book ch. 5): the book's algorithms (SPHINT, IKM, IKM*, TFKM*, RIKM)
// against the printed and derived numbers (notes ch3-5 §3, test vectors 19–24), the forward
// kinematics, the analytical module against its NUMERICAL twin (spherical cut joints), finite
// differences, workspace errors and the hybrid dynamics of models/spindle/active_ankle.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <random>

#include "spindle/error.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "spindle/hybrid/hybrid_data.hpp"
#include "spindle/hybrid/hybrid_model.hpp"
#include "spindle/io/submechanism_file.hpp"
#include "spindle/submechanisms/active_ankle.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/registry.hpp"
#include "test_models.hpp"
#include "twin_checks.hpp"

using namespace spindle;
using namespace spindle::active_ankle;  // NOLINT(google-build-using-namespace): the book's algorithms

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kMm = 1e-3;

// The book's dimensions d = r = 35 mm, l = 100 mm.
const ActiveAnkleGeometry& book() {
  static const ActiveAnkleGeometry g = ActiveAnkleGeometry::book(35 * kMm, 35 * kMm, 100 * kMm);
  return g;
}

double maxAbs(const MatrixX& a) { return a.cwiseAbs().maxCoeff(); }

std::string yml(const std::string& name) { return test::modelPath("spindle/active_ankle/" + name); }

ModuleSpec moduleSpec(const std::string& file) { return loadSubmechanismFile(yml(file)).modules.at(0); }

std::shared_ptr<const ActiveAnkleModule> makeAnkle() {
  const SubmechanismPtr m = createSubmechanism(moduleSpec("active_ankle.yml"), "active_ankle.yml");
  auto a = std::dynamic_pointer_cast<const ActiveAnkleModule>(m);
  if (!a) throw std::runtime_error("the registry did not build an ActiveAnkleModule but " + m->typeName());
  return a;
}

// The pose of FK(5°, 10°, 15°) (notes §3.8 [DERIVED]; e in mm).
Matrix3 rotation51015() {
  Matrix3 R;
  R << 0.9533157237, -0.2471034868, 0.1735770655, 0.2582203757, 0.9650686929, -0.0443244350, -0.1565610693,
      0.0870763159, 0.9838223146;
  return R;
}

Vector3 randomCranks(std::mt19937& rng, double range) {
  std::uniform_real_distribution<double> u(-range, range);
  return {u(rng), u(rng), u(rng)};
}

// ---------------------------------------------------------------------------------------------
// The book's algorithms on the book's geometry.

TEST(ActiveAnkleKinematics, SphintTestVector) {
  // Centres (0,0,100), (100,0,0), (0,100,0) mm, radii 100 mm: p± = (200/3)(1,1,1) mm and 0.
  const std::array<Vector3, 3> m = {Vector3(0, 0, 0.1), Vector3(0.1, 0, 0), Vector3(0, 0.1, 0)};
  Vector3 plus, minus;
  ASSERT_EQ(sphereIntersection(m, Vector3::Constant(0.1), plus, minus), nullptr);
  const Vector3 far = Vector3::Constant(0.2 / 3.0);
  // Which root is "+" depends on the orientation of (m1, m2, m3); the pair is the test.
  const bool plus_far = plus.norm() > minus.norm();
  EXPECT_LT(((plus_far ? plus : minus) - far).norm(), 1e-15);
  EXPECT_LT((plus_far ? minus : plus).norm(), 1e-15);
  // Radii too small to meet; collinear centres.
  EXPECT_NE(sphereIntersection(m, Vector3::Constant(0.05), plus, minus), nullptr);
  const std::array<Vector3, 3> line = {Vector3(0, 0, 0), Vector3(0.1, 0, 0), Vector3(0.2, 0, 0)};
  EXPECT_NE(sphereIntersection(line, Vector3::Constant(0.1), plus, minus), nullptr);
}

TEST(ActiveAnkleKinematics, ZeroConfiguration) {
  // IKM*(I, 0) = 0 (candidates {0, π}; atan2(0, 0) = 0); all rods 100 mm; FK(0) = (I, 0).
  Vector3 q = Vector3::Constant(1.0);
  ASSERT_EQ(relaxedInverseKinematics(book(), AnklePose{}, q), nullptr);
  EXPECT_LT(q.norm(), 1e-15);
  ASSERT_EQ(inverseKinematics(book(), AnklePose{}, q), nullptr);
  EXPECT_LT(q.norm(), 1e-15);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR((eePoint(book(), i, AnklePose{}) - crankPoint(book(), i, Vector3::Zero())).norm(), 0.1, 1e-17);
  }
  AnklePose pose;
  pose.R = Eigen::AngleAxisd(0.1, Vector3(1, 2, 3).normalized()).toRotationMatrix();
  pose.e = Vector3(1e-3, -2e-3, 1e-3);
  ASSERT_EQ(forwardKinematics(book(), Vector3::Zero(), pose), nullptr);
  EXPECT_LT((pose.R - Matrix3::Identity()).norm(), 1e-14);
  EXPECT_LT(pose.e.norm(), 1e-15);
}

TEST(ActiveAnkleKinematics, ForwardKinematics51015AndIkm) {
  const Vector3 q(5 * kDeg, 10 * kDeg, 15 * kDeg);
  AnklePose pose;
  ASSERT_EQ(forwardKinematics(book(), q, pose), nullptr);
  EXPECT_LT(maxAbs(pose.R - rotation51015()), 1e-9);
  EXPECT_LT(maxAbs(pose.e / kMm - Vector3(0.01288069, 0.15194949, 0.38076862)), 1e-8);
  const Eigen::AngleAxisd aa(pose.R);
  EXPECT_NEAR(aa.angle(), 0.31400762, 1e-8);
  EXPECT_LT((aa.axis() - Vector3(0.21271016, 0.53442415, 0.81801297)).norm(), 1e-7);
  EXPECT_LT(maxAbs(rodLengthErrors(book(), q, pose)), 1e-16);
  // IKM (Alg. 5.1) of the FK pose returns the crank angles.
  Vector3 back;
  ASSERT_EQ(inverseKinematics(book(), pose, back), nullptr);
  EXPECT_LT(maxAbs(back - q), 1e-12);
  // IKM* of the exact pose too (its rods are then equal per leg).
  ASSERT_EQ(relaxedInverseKinematics(book(), pose, back), nullptr);
  EXPECT_LT(maxAbs(back - q), 1e-12);
  // TFKM* of (q, R) returns e.
  Vector3 e;
  ASSERT_EQ(relaxedTranslativeForwardKinematics(book(), q, pose.R, AnkleMode::Normal, e), nullptr);
  EXPECT_LT((e - pose.e).norm(), 1e-16);
}

TEST(ActiveAnkleKinematics, ForwardKinematicsFig55Posture) {
  // q = (−25°, 0, 0): a −25° rotation about x and e ≈ (1.1544, 0.0067, 0.0067) mm (notes §3.8).
  AnklePose pose;
  ASSERT_EQ(forwardKinematics(book(), Vector3(-25 * kDeg, 0, 0), pose), nullptr);
  const Eigen::AngleAxisd aa(pose.R);
  EXPECT_NEAR(aa.angle(), 0.436332, 1e-6);
  EXPECT_LT((aa.axis() - Vector3(-1, 5.5e-5, 1.2e-5)).norm(), 1e-5);
  EXPECT_LT(maxAbs(pose.e / kMm - Vector3(1.15439, 0.00666, 0.00666)), 1e-5);
  // Errata (notes §5 items 10, 11): the crank angle is signed. Alg. 5.1's unsigned ∠(d, r) and
  // Alg. 5.7's literal min(|q+|, |q−|) would both return +25°.
  Vector3 q;
  ASSERT_EQ(inverseKinematics(book(), pose, q), nullptr);
  EXPECT_LT(maxAbs(q - Vector3(-25 * kDeg, 0, 0)), 1e-12);
  ASSERT_EQ(relaxedInverseKinematics(book(), pose, q), nullptr);
  EXPECT_LT(maxAbs(q - Vector3(-25 * kDeg, 0, 0)), 1e-12);
}

// Table 5.6: RIKM for the book's (rounded) axis u ≈ (0.2127, 0.5344, 0.8180), angle 0.3140 rad.
Matrix3 bookRotation() {
  return Eigen::AngleAxisd(0.3140, Vector3(0.2127, 0.5344, 0.8180).normalized()).toRotationMatrix();
}

TEST(ActiveAnkleKinematics, RikmTable56NormalMode) {
  // The book's ε = 1e-6 "mm" is on E_rgd in mm², i.e. 1e-12 m².
  const double eps = 1e-12;
  RotativeIkResult r0;
  // Iteration 0 (q = IKM*(R, 0)): the book prints q = (0.0872, 0.1745, 0.2612), E_rgd = 0.3370 mm².
  EXPECT_NE(rotativeInverseKinematics(book(), bookRotation(), AnkleMode::Normal, eps, 0, r0), nullptr);
  EXPECT_LT(maxAbs(r0.q - Vector3(0.0872, 0.1745, 0.2612)), 5e-5);
  // Erratum (notes §5 item 14): E_rgd(0) is 0.3335 mm² from the book's own formulas, not 0.3370.
  EXPECT_NEAR(r0.rigidity_error / (kMm * kMm), 0.3335, 5e-4);

  RotativeIkResult r;
  ASSERT_EQ(rotativeInverseKinematics(book(), bookRotation(), AnkleMode::Normal, eps, 50, r), nullptr);
  EXPECT_EQ(r.updates, 2);  // the book's Table 5.6: two updates of e
  EXPECT_LT(r.rigidity_error, eps);
  // The book's final column q = (0.0872, 0.1748, 0.2614), e = (0.0127, 0.1515, 0.3807) mm; its q_y,
  // q_z are 3–4e-4 rad off its own algorithm (notes §5 item 14), hence the tolerances.
  EXPECT_LT(maxAbs(r.q - Vector3(0.0872, 0.1748, 0.2614)), 5e-4);
  EXPECT_LT(maxAbs(r.e / kMm - Vector3(0.0127, 0.1515, 0.3807)), 5e-4);
  // The rounded axis and angle are those of FK(5°, 10°, 15°).
  EXPECT_LT(maxAbs(r.q - Vector3(5, 10, 15) * kDeg), 1e-4);
}

TEST(ActiveAnkleKinematics, RikmExactRotationConverges) {
  AnklePose pose;
  const Vector3 q(5 * kDeg, 10 * kDeg, 15 * kDeg);
  ASSERT_EQ(forwardKinematics(book(), q, pose), nullptr);
  RotativeIkResult r;
  ASSERT_EQ(rotativeInverseKinematics(book(), pose.R, AnkleMode::Normal, 1e-30, 100, r), nullptr);
  EXPECT_LT(maxAbs(r.q - q), 1e-12);
  EXPECT_LT(maxAbs(r.e - pose.e), 1e-14);
  std::printf("[ RIKM ] exact FK(5, 10, 15 deg) rotation: %d TFKM* updates to E_rgd < 1e-30 m^2\n", r.updates);
}

TEST(ActiveAnkleKinematics, RikmTable56UpsideDownMode) {
  // Fig. 5.8: q = (0.4566, 0.2377, 0.4663), e = (65.6274, 65.9876, 66.7599) mm, the other TFKM* root.
  RotativeIkResult r;
  ASSERT_EQ(rotativeInverseKinematics(book(), bookRotation(), AnkleMode::UpsideDown, 1e-12, 50, r), nullptr);
  EXPECT_LT(maxAbs(r.q - Vector3(0.4566, 0.2377, 0.4663)), 5e-5);
  EXPECT_LT(maxAbs(r.e / kMm - Vector3(65.6274, 65.9876, 66.7599)), 5e-5);
  EXPECT_EQ(r.updates, 6);  // notes §3.8: E_rgd 0.3335, 156.8, 1.601, ... 3.21e-8 mm²
  // It is a true assembly of the mechanism: all six rods of length l.
  AnklePose pose;
  pose.R = bookRotation();
  pose.e = r.e;
  EXPECT_LT(maxAbs(rodLengthErrors(book(), r.q, pose)), 1e-6);  // √ε
}

// Every forward solution: checked by the closed-form IKM (an independent method), rod lengths,
// distinctness, and stability of the count under a finer seed grid.
TEST(ActiveAnkleKinematics, AllAssemblyModes) {
  const ActiveAnkleGeometry& g = book();
  const AnklePose reference;
  std::mt19937 rng(29);
  std::vector<Vector3> us = {Vector3::Zero(), Vector3(5, 10, 15) * kDeg};
  for (int it = 0; it < 4; ++it) us.push_back(randomCranks(rng, 25 * kDeg));
  for (const Vector3& u : us) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<AnklePose> modes = forwardKinematicsAll(g, u, reference);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const std::vector<AnklePose> fine = forwardKinematicsAll(g, u, reference, 20);
    ASSERT_FALSE(modes.empty());
    EXPECT_EQ(modes.size(), fine.size()) << "u = " << u.transpose();
    // The physical pose (Newton from the reference) is among them, and nearest the reference.
    AnklePose physical;
    ASSERT_EQ(forwardKinematics(g, u, physical), nullptr);
    EXPECT_LT(maxAbs(modes[0].R - physical.R), 1e-10);
    EXPECT_LT(maxAbs(modes[0].e - physical.e), 1e-12);
    double e_ik = 0.0;
    double e_rod = 0.0;
    double gap = kPi;
    for (std::size_t a = 0; a < modes.size(); ++a) {
      const AnklePose& p = modes[a];
      EXPECT_LT(maxAbs(p.R.transpose() * p.R - Matrix3::Identity()), 1e-12);
      EXPECT_GT(p.R.determinant(), 0.0);
      // The rods, with the crank points rotated here (not by crankPoints).
      for (int i = 0; i < 6; ++i) {
        const int k = i / 2;
        const Vector3 c = g.centre[k] + Eigen::AngleAxisd(u[k], g.axis[k]) * g.crank_point[i];
        e_rod = std::max(e_rod, std::abs((p.e + p.R * g.ee_point[i] - c).norm() - g.rod_length[i]));
      }
      Vector3 q;
      ASSERT_EQ(inverseKinematics(g, p, q), nullptr) << "mode " << a << " of u = " << u.transpose();
      if (u.isZero()) {
        // The symmetric layout at u = 0 has modes where a leg's two rods fit two crank angles, and
        // IKM returns either: its answer must close the rods too.
        EXPECT_LT(rodLengthErrors(g, q, p).cwiseAbs().maxCoeff(), 1e-12);
      } else {
        e_ik = std::max(e_ik, maxAbs(q - u));
      }
      for (std::size_t b = 0; b < a; ++b) {
        gap = std::min(gap, std::max(maxAbs(p.R - modes[b].R), maxAbs(p.e - modes[b].e) / 0.1));
      }
      const bool in_fine = std::any_of(fine.begin(), fine.end(), [&](const AnklePose& f) {
        return maxAbs(f.R - p.R) < 1e-8 && maxAbs(f.e - p.e) < 1e-9;
      });
      EXPECT_TRUE(in_fine);
    }
    EXPECT_LT(e_ik, 1e-10);
    EXPECT_LT(e_rod, 1e-12);
    EXPECT_GT(gap, 1e-6);
    std::printf(
        "[ ankle ] u = (%+.3f %+.3f %+.3f): %zu modes (12^3 grid, %.0f ms; 20^3: %zu), IKM - u %.1e rad, "
        "rod errors %.1e m, closest pair %.2e\n",
        u[0], u[1], u[2], modes.size(), ms, fine.size(), e_ik, e_rod, gap);
  }
}

TEST(ActiveAnkleKinematics, NoAssemblyModeWhenTheRodsAreTooShort) {
  ActiveAnkleGeometry g = book();
  g.rod_length.fill(10 * kMm);  // the EE points are 50-70 mm apart, the crank points of two legs > 100 mm
  EXPECT_TRUE(forwardKinematicsAll(g, Vector3::Zero(), AnklePose()).empty());
  EXPECT_TRUE(forwardKinematicsAll(book(), Vector3(std::nan(""), 0, 0), AnklePose()).empty());
}

// ---------------------------------------------------------------------------------------------
// The module on models/spindle/active_ankle.

TEST(ActiveAnkleModule, GeometryFromTheUrdf) {
  const auto a = makeAnkle();
  EXPECT_EQ(a->typeName(), "3-R[2-SS]");
  EXPECT_EQ(a->n(), 21);
  EXPECT_EQ(a->m(), 3);
  EXPECT_EQ(a->p(), 3);
  EXPECT_EQ(a->loops(), 5);
  EXPECT_EQ(a->platformLink(), "platform");
  EXPECT_EQ(a->baseLink(), "base");
  // The URDF holds the book's layout (eqs. 5.1, 5.2) with d = r = 35 mm, l = 100 mm.
  const ActiveAnkleGeometry& g = a->geometry();
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT((g.centre[k] - book().centre[k]).norm(), 1e-15);
    EXPECT_LT((g.axis[k] - book().axis[k]).norm(), 1e-15);
  }
  for (int i = 0; i < 6; ++i) {
    EXPECT_LT((g.crank_point[i] - book().crank_point[i]).norm(), 1e-15) << i;
    EXPECT_LT((g.ee_point[i] - book().ee_point[i]).norm(), 1e-15) << i;
    EXPECT_NEAR(g.rod_length[i], 0.1, 1e-15);
  }
  const ModuleState s = a->createState();
  EXPECT_LT(maxAbs(s.q), 1e-14);
}

TEST(ActiveAnkleModule, AgreesWithNumericalSphericalCuts) {
  const auto a = makeAnkle();
  // The twin's default residual tolerance (1e-13 m) leaves ~3e-12 rad in q: tighten it so that the
  // comparison measures the closed form, not the twin's stopping rule.
  NumericalOptions tight;
  tight.tolerance = 1e-16;
  const NumericalModule numerical(moduleSpec("active_ankle_numerical.yml"), "active_ankle_numerical.yml", "", tight);
  EXPECT_EQ(numerical.constraintRows(), 18);
  ModuleState sa = a->createState(), sn = numerical.createState();
  std::mt19937 rng(5);
  double eq = 0.0, eG = 0.0, eg = 0.0;
  for (int it = 0; it < 100; ++it) {
    const Vector3 y = randomCranks(rng, 20 * kDeg);
    const VectorX yd = test::randomVector(3, rng) * 2.0;
    a->closure(y, yd, sa);
    numerical.closure(y, yd, sn);
    eq = std::max(eq, maxAbs(sa.q - sn.q));
    eG = std::max(eG, maxAbs(sa.G - sn.G));
    eg = std::max(eg, maxAbs(sa.g - sn.g));
    EXPECT_LT(maxAbs(numerical.residual(sa.q)), 1e-14);
    EXPECT_EQ(maxAbs(sa.Gu - MatrixX::Identity(3, 3)), 0.0);
  }
  EXPECT_LT(eq, 1e-10);
  EXPECT_LT(eG, 1e-10);
  EXPECT_LT(eg, 1e-10);
  std::printf("[ ankle ] vs NUMERICAL: max |dq| = %.2e, |dG| = %.2e, |dg| = %.2e\n", eq, eG, eg);
}

TEST(ActiveAnkleModule, DerivativesMatchFiniteDifferences) {
  const auto a = makeAnkle();
  std::mt19937 rng(9);
  const test::DerivativeErrors e = test::compareWithFiniteDifferences(
      *a, [](std::mt19937& r) { return VectorX(randomCranks(r, 20 * kDeg)); }, 30, rng);
  EXPECT_LT(e.G, 1e-9);
  EXPECT_LT(e.g, 1e-8);
  std::printf("[ ankle ] vs finite differences: max |dG| = %.2e, |dg| = %.2e\n", e.G, e.g);
}

TEST(ActiveAnkleModule, ForwardMapAndRotativeInverse) {
  const auto a = makeAnkle();
  ModuleState s = a->createState();
  std::mt19937 rng(13);
  double eu = 0.0, er = 0.0;
  for (int it = 0; it < 50; ++it) {
    const Vector3 u = randomCranks(rng, 20 * kDeg);
    a->independentFromActuated(u, s);
    eu = std::max(eu, maxAbs(s.q(a->activeIndex()) - u));
    EXPECT_LT(maxAbs(s.y - u), 1e-15);
    // RIKM of the platform orientation returns the crank angles and the parasitic shift.
    AnklePose pose;
    a->platformPose(u, pose);
    Vector3 e;
    const Vector3 y = a->rotativeInverse(pose.R, &e);
    er = std::max({er, maxAbs(y - u), maxAbs(e - pose.e)});
  }
  EXPECT_LT(eu, 1e-12);
  EXPECT_LT(er, 1e-10);
  std::printf("[ ankle ] u -> y -> u: %.2e rad; RIKM(R_E(y)) - y: %.2e\n", eu, er);
}

TEST(ActiveAnkleModule, OutOfWorkspaceThrowsAndKeepsTheState) {
  const auto a = makeAnkle();
  ModuleState s = a->createState();
  a->closure(Vector3(0.1, -0.05, 0.2), Vector3(0.5, 0.1, -0.2), s);
  const VectorX y = s.y, q = s.q, g = s.g;
  const MatrixX G = s.G;
  const auto unchanged = [&] { return s.y == y && s.q == q && s.G == G && s.g == g; };
  for (const Vector3& bad : {Vector3(2.5, 0, 0), Vector3(1.5, -1.5, 1.5), Vector3(std::nan(""), 0, 0)}) {
    try {
      a->closure(bad, Vector3::Zero(), s);
      ADD_FAILURE() << "y = " << bad.transpose() << " should be outside the workspace";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("active_ankle"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(unchanged());
  }
  EXPECT_THROW(a->independentFromActuated(Vector3(3, 3, 3), s), NumericalError);
  EXPECT_THROW(a->rotativeInverse(Matrix3(Eigen::AngleAxisd(2.0, Vector3::UnitX()))), NumericalError);
  // Still usable.
  a->closure(Vector3(-0.1, 0.1, 0.0), Vector3::Zero(), s);
  EXPECT_LT(maxAbs(s.y - Vector3(-0.1, 0.1, 0.0)), 0.0 + 1e-16);
}

TEST(ActiveAnkleModule, RejectsTreesThatAreNotAnAnkle) {
  const ModuleSpec good = moduleSpec("active_ankle.yml");
  const auto expectModelError = [&](const ModuleSpec& spec, const std::string& reason) {
    try {
      createSubmechanism(spec, "test.yml");
      ADD_FAILURE() << "expected ModelError containing '" << reason << "'";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  ModuleSpec s = good;
  s.spanning_tree.pop_back();
  expectModelError(s, "21 spanning-tree joints");
  s = good;
  s.active = {"crank_x", "crank_y", "rod1_u1"};
  s.independent = s.active;
  expectModelError(s, "must carry the three cranks and the platform's chain");
  s = good;
  s.independent = {"crank_y", "crank_x", "crank_z"};
  expectModelError(s, "in the same order");
  s = good;
  s.file_path.clear();
  expectModelError(s, "needs a file_path");
}

// The model's URDF text.
std::string modelUrdf() {
  std::ifstream in(yml("active_ankle.urdf"));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Sets the attribute that `element` (e.g. "<axis xyz=\"") opens, inside joint `joint`, to `value`.
void setInJoint(std::string& text, const std::string& joint, const std::string& element, const std::string& value) {
  const std::size_t j = text.find("<joint name=\"" + joint + "\"");
  ASSERT_NE(j, std::string::npos) << joint;
  const std::size_t a = text.find(element, j) + element.size();
  text.replace(a, text.find('"', a) - a, value);
}

// The module on an edited copy of the model against the NUMERICAL twin on the same file:
// max |dq|, |dG|, |dg| over 30 random states.
double twinDifference(const std::string& text, const std::string& name) {
  ModuleSpec spec = moduleSpec("active_ankle.yml");
  spec.file_path = test::writeTempFile(name, text);
  ModuleSpec twin = moduleSpec("active_ankle_numerical.yml");
  twin.file_path = spec.file_path;
  const SubmechanismPtr a = createSubmechanism(spec, "test.yml");
  EXPECT_EQ(a->typeName(), "3-R[2-SS]");
  const auto& ankle = dynamic_cast<const ActiveAnkleModule&>(*a);
  std::printf("[ ankle ] %s: rod 1 %.6f m, e_1 = (%.6f %.6f %.6f) m\n", name.c_str(), ankle.geometry().rod_length[0],
              ankle.geometry().ee_point[0].x(), ankle.geometry().ee_point[0].y(), ankle.geometry().ee_point[0].z());
  NumericalOptions tight;
  tight.tolerance = 1e-16;
  const NumericalModule numerical(twin, "test.yml", "", tight);
  ModuleState sa = a->createState(), sn = numerical.createState();
  std::mt19937 rng(21);
  double e = 0.0;
  for (int it = 0; it < 30; ++it) {
    const Vector3 y = randomCranks(rng, 20 * kDeg);
    const VectorX yd = test::randomVector(3, rng);
    a->closure(y, yd, sa);
    numerical.closure(y, yd, sn);
    e = std::max({e, maxAbs(sa.q - sn.q), maxAbs(sa.G - sn.G), maxAbs(sa.g - sn.g)});
  }
  return e;
}

TEST(ActiveAnkleModule, PermutedChainAxesAgreeWithNumerical) {
  // The platform's revolutes about z, x, y instead of x, y, z: the chain angles change, the
  // mechanism does not; the module reads the axes from the URDF.
  std::string text = modelUrdf();
  setInJoint(text, "ee_rx", "<axis xyz=\"", "0 0 1");
  setInJoint(text, "ee_ry", "<axis xyz=\"", "1 0 0");
  setInJoint(text, "ee_rz", "<axis xyz=\"", "0 1 0");
  const double e = twinDifference(text, "spindle_ankle_zxy.urdf");
  EXPECT_LT(e, 1e-10);
  std::printf("[ ankle ] chain z-x-y vs NUMERICAL: max |dq|, |dG|, |dg| = %.2e\n", e);
}

TEST(ActiveAnkleModule, AsymmetricRodAgreesWithNumerical) {
  // Rod 1 one millimetre shorter (its platform point moves with it): not the book's symmetric
  // layout; the geometry comes from the URDF, nothing assumes d = r or equal rods.
  std::string text = modelUrdf();
  setInJoint(text, "rod1_end_fixed", "<origin xyz=\"", "0 0 -0.099");
  const double e = twinDifference(text, "spindle_ankle_short_rod.urdf");
  EXPECT_LT(e, 1e-10);
  std::printf("[ ankle ] rod 1 99 mm vs NUMERICAL: max |dq|, |dG|, |dg| = %.2e\n", e);
}

TEST(ActiveAnkleModule, RegistryKnowsIt) {
  for (const char* alias : {"3-R[2-SS]", "3RUS2", "3RUS2_ANKLE", "3R2SS", "ACTIVE_ANKLE"}) {
    EXPECT_EQ(classifyModuleType(alias), ModuleKind::Analytical) << alias;
    EXPECT_EQ(canonicalModuleType(alias), "3-R[2-SS]") << alias;
  }
  const std::vector<std::string> impl = implementedAnalyticalTypes();
  EXPECT_NE(std::find(impl.begin(), impl.end(), "3-R[2-SS]"), impl.end());
}

TEST(ActiveAnkleModule, HybridDynamicsRoundTrip) {
  const HybridModel hm = loadHybridModel(yml("active_ankle.urdf"), yml("active_ankle.yml"));
  ASSERT_EQ(hm.m, 3);
  ASSERT_EQ(hm.moduleCount(), 1);
  EXPECT_EQ(hm.modules[0]->typeName(), "3-R[2-SS]");
  EXPECT_TRUE(hm.warnings.empty());
  HybridOptions strict;
  strict.strict = true;  // plausible inertias, module URDF = spanning tree
  EXPECT_NO_THROW(loadHybridModel(yml("active_ankle.urdf"), yml("active_ankle.yml"), strict));
  const HybridModel hn = loadHybridModel(yml("active_ankle.urdf"), yml("active_ankle_numerical.yml"));
  HybridData d(hm), dn(hn);
  std::mt19937 rng(3);
  double e = 0.0, et = 0.0;
  for (int it = 0; it < 20; ++it) {
    const Vector3 y = randomCranks(rng, 15 * kDeg);
    const VectorX yd = test::randomVector(3, rng), ydd = test::randomVector(3, rng);
    inverseDynamics(hm, d, y, yd, ydd);
    const VectorX tau_u = d.tau_u;
    inverseDynamics(hn, dn, y, yd, ydd);
    et = std::max(et, test::relErr(tau_u, dn.tau_u));
    forwardDynamics(hm, d, y, yd, tau_u);
    e = std::max(e, maxAbs(d.ydd - ydd));
  }
  EXPECT_LT(e, 1e-9);
  EXPECT_LT(et, 1e-10);
  std::printf("[ ankle ] ID -> FD: max |dydd| = %.2e; tau_u vs NUMERICAL: %.2e (relative)\n", e, et);
}

// The platform pose of a state, read from the chain (tx, ty, tz, rx, ry, rz about the base axes
// in this model): R = R_x R_y R_z.
AnklePose chainPose(const ModuleState& s) {
  AnklePose p;
  p.e = s.q.segment<3>(3);
  p.R = (Eigen::AngleAxisd(s.q[6], Vector3::UnitX()) * Eigen::AngleAxisd(s.q[7], Vector3::UnitY()) *
         Eigen::AngleAxisd(s.q[8], Vector3::UnitZ()))
            .toRotationMatrix();
  return p;
}

TEST(ActiveAnkleModule, AssemblyModesAndModeSelection) {
  const auto a = makeAnkle();
  ASSERT_EQ(a->spec().spanning_tree[3], "ee_tx");
  ASSERT_EQ(a->spec().spanning_tree[8], "ee_rz");
  ModuleState s = a->createState();
  std::mt19937 rng(31);
  for (int it = 0; it < 5; ++it) {
    const Vector3 u = randomCranks(rng, 20 * kDeg);
    a->independentFromActuated(u, s);
    const std::vector<VectorX> ys = a->assemblyModes(u);
    ASSERT_EQ(ys.size(), 1U);
    EXPECT_EQ(ys[0], VectorX(u));
    const std::vector<AnklePose> poses = a->platformPoses(u);
    ASSERT_GE(poses.size(), 2U);
    const AnklePose now = chainPose(s);
    EXPECT_LT(maxAbs(poses[0].R - now.R), 1e-10);
    EXPECT_LT(maxAbs(poses[0].e - now.e), 1e-12);
    // Every mode the URDF limits allow can be selected, and the state then is in that mode, and
    // stays in it for a nearby u (continuity).
    int selected = 0;
    for (const AnklePose& p : poses) {
      ModuleState t = a->createState();
      try {
        a->closureFrom(p, u, Vector3::Zero(), t);
      } catch (const NumericalError&) {
        // A mode beyond the URDF limits: the state and its warm start are as they were.
        EXPECT_TRUE(t.q.isZero());
        a->closure(u, Vector3::Zero(), t);
        EXPECT_LT(maxAbs(chainPose(t).R - poses[0].R), 1e-10);
        continue;
      }
      ++selected;
      EXPECT_LT(maxAbs(chainPose(t).R - p.R), 1e-10);
      EXPECT_LT(maxAbs(chainPose(t).e - p.e), 1e-12);
      const Vector3 du(1e-3, -1e-3, 2e-3);
      a->closure(u + du, Vector3::Zero(), t);
      EXPECT_LT(maxAbs(chainPose(t).R - p.R), 1e-2);
    }
    EXPECT_GE(selected, 1);
    std::printf("[ ankle ] u = (%+.3f %+.3f %+.3f): %zu platform poses, %d within the URDF limits\n", u[0], u[1], u[2],
                poses.size(), selected);
  }
  EXPECT_THROW((void)a->assemblyModes(Vector3(0, 0, std::nan(""))), NumericalError);
  EXPECT_TRUE(a->assemblyModes(Vector3(3, 3, 3)).empty());
}

}  // namespace
