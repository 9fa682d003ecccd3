// The book-dimension models of models/spindle/book: each analytical module equals its NUMERICAL
// twin (the same URDF, closed by Newton's method on the cut joints) over the ROM, and inverse then
// forward dynamics returns ÿ on the whole model. Also: 2UPS-1U (book ch. 20) loads as the 2-SPU+1U.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "spindle/error.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "spindle/hybrid/hybrid_data.hpp"
#include "spindle/hybrid/hybrid_model.hpp"
#include "spindle/submechanisms/registry.hpp"
#include "test_models.hpp"

using namespace spindle;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string bookFile(const std::string& name) { return test::modelPath("spindle/book/" + name); }

HybridModel load(const std::string& name, const std::string& suffix = "") {
  return loadHybridModel(bookFile(name + ".urdf"), bookFile(name + suffix + ".yml"));
}

double maxAbs(const MatrixX& m) { return m.size() ? m.cwiseAbs().maxCoeff() : 0.0; }

// A random (roll, pitch) inside the model's ROM (the Roll and Pitch joint limits).
Eigen::Vector2d randomInRom(const HybridModel& hm, std::mt19937& rng) {
  Eigen::Vector2d y;
  for (int i = 0; i < 2; ++i) {
    const JointLimits& l = hm.tree.limits[hm.tree.jointIndex(i == 0 ? "Roll" : "Pitch")];
    std::uniform_real_distribution<double> d(l.lower, l.upper);
    y[i] = d(rng);
  }
  return y;
}

class BookModel : public ::testing::TestWithParam<std::string> {};

TEST_P(BookModel, AnalyticalEqualsNumericalTwinOverTheRom) {
  const HybridModel a = load(GetParam()), n = load(GetParam(), "_numerical");
  ASSERT_FALSE(a.modules[0]->typeName() == "NUMERICAL");
  ASSERT_EQ(n.modules[0]->typeName(), "NUMERICAL");
  ModuleState sa = a.modules[0]->createState(), sn = n.modules[0]->createState();
  std::mt19937 rng(11);
  double worst = 0.0;
  for (int it = 0; it < 100; ++it) {
    const Eigen::Vector2d y = randomInRom(a, rng);
    const VectorX yd = test::randomVector(2, rng);
    a.modules[0]->closure(y, yd, sa);
    n.modules[0]->closure(y, yd, sn);
    worst = std::max({worst, maxAbs(sa.q - sn.q), maxAbs(sa.G - sn.G), maxAbs(sa.g - sn.g)});
  }
  EXPECT_LT(worst, 1e-10) << GetParam();
  std::printf("%s: analytical vs NUMERICAL over the ROM, max |Δq|, |ΔG|, |Δg| = %.2e\n", GetParam().c_str(), worst);
}

TEST_P(BookModel, InverseThenForwardDynamicsRoundTrip) {
  const HybridModel hm = load(GetParam());
  HybridData hd(hm);
  std::mt19937 rng(3);
  double worst = 0.0, power = 0.0;
  for (int it = 0; it < 20; ++it) {
    const Eigen::Vector2d y = randomInRom(hm, rng) * 0.5;
    const VectorX yd = test::randomVector(2, rng), ydd = test::randomVector(2, rng);
    inverseDynamics(hm, hd, y, yd, ydd);
    const VectorX tau_u = hd.tau_u;
    // Power balance τ_uᵀ u̇ = τ_yᵀ ẏ = τᵀ q̇.
    power = std::max(
        {power, std::abs(tau_u.dot(hd.ud) - hd.tau_y.dot(yd)), std::abs(hd.tau.dot(hd.qd) - hd.tau_y.dot(yd))});
    forwardDynamics(hm, hd, y, yd, tau_u);
    worst = std::max(worst, maxAbs(hd.ydd - ydd));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(power, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Chapter4, BookModel,
                         ::testing::Values("ankle_2sprr1u_table_4_1", "torso_2spu1u_table_4_4",
                                           "ankle_2spu1u_table_4_6"));
INSTANTIATE_TEST_SUITE_P(Chapter20, BookModel, ::testing::Values("rcm_2ups1u_table_20_4"));

TEST(BookModels, TwoUpsOneULoadsAsTheSpuModule) {
  // 2UPS-1U (book ch. 20) and 2-SPU+1U differ in which end of each rod has the spherical joint;
  // in the spanning tree both are two revolutes at the base, the prismatic rod and a spherical
  // cut at the platform, so the one closed form serves both.
  std::ifstream in(bookFile("torso_2spu1u_table_4_4.yml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yml = text.str();
  const std::string from = "type: \"2SPU+1U\"";
  ASSERT_NE(yml.find(from), std::string::npos);
  yml.replace(yml.find(from), from.size(), "type: \"2UPS-1U\"");
  // The submechanism file names its URDF relative to itself: write it next to a copy of the URDF.
  std::ifstream urdf_in(bookFile("torso_2spu1u_table_4_4.urdf"));
  std::stringstream urdf;
  urdf << urdf_in.rdbuf();
  const std::string urdf_path = test::writeTempFile("torso_2spu1u_table_4_4.urdf", urdf.str());
  const std::string base = urdf_path.substr(urdf_path.rfind('/') + 1);
  yml.replace(yml.find("file_path: \"torso_2spu1u_table_4_4.urdf\""),
              std::string("file_path: \"torso_2spu1u_table_4_4.urdf\"").size(), "file_path: \"" + base + "\"");
  const std::string yml_path = test::writeTempFile("torso_2ups1u.yml", yml);
  const HybridModel ups = loadHybridModel(urdf_path, yml_path), spu = load("torso_2spu1u_table_4_4");
  EXPECT_EQ(ups.modules[0]->typeName(), "2-SPU+1U");
  EXPECT_EQ(canonicalModuleType("2UPS-1U"), "2-SPU+1U");
  EXPECT_EQ(canonicalModuleType("2-UPS+1U"), "2-SPU+1U");
  ModuleState a = ups.modules[0]->createState(), b = spu.modules[0]->createState();
  const Eigen::Vector2d y(10 * kDeg, -15 * kDeg), yd(0.3, -0.2);
  ups.modules[0]->closure(y, yd, a);
  spu.modules[0]->closure(y, yd, b);
  EXPECT_EQ(maxAbs(a.q - b.q), 0.0);
  EXPECT_EQ(maxAbs(a.G - b.G), 0.0);
}

}  // namespace

namespace {

// The torso's forward kinematics by elimination, independent of the module: with R = Rx(θ) Ry(φ)
// each rod length d_i² = ‖s_i‖² + ‖f_i‖² − 2 (Rx(θ)ᵀ s_i)·(Ry(φ) f_i) is linear in (cos φ, sin φ)
// for a fixed θ. Solving the two legs for (cos φ, sin φ) = (N_c, N_s)/Δ by Cramer's rule, the
// assembly modes are the roots of H(θ) = N_c² + N_s² − Δ² (no poles), each with one φ. For
// d₁ ≠ d₂ only: with equal lengths the mirror-symmetric legs give one equation at θ = 0 and
// θ = π, where both φ of it are modes (H has a double root there).
std::vector<Eigen::Vector2d> torsoModesByElimination(const Eigen::Vector2d& d_mm) {
  const Vector3 s[2] = {Vector3(-80.49, 20, -210), Vector3(-80.49, -20, -210)};
  const Vector3 f[2] = {Vector3(-91.22, 76.81, 23), Vector3(-91.22, -76.81, 23)};
  struct Cramer {
    double Nc, Ns, det;
  };
  const auto cramer = [&](double theta) {
    double A[2], B[2], C[2];
    for (int i = 0; i < 2; ++i) {
      const Vector3 a = Eigen::AngleAxisd(theta, Vector3::UnitX()).toRotationMatrix().transpose() * s[i];
      A[i] = a.x() * f[i].x() + a.z() * f[i].z();
      B[i] = a.x() * f[i].z() - a.z() * f[i].x();
      C[i] = 0.5 * (s[i].squaredNorm() + f[i].squaredNorm() - d_mm[i] * d_mm[i]) - a.y() * f[i].y();
    }
    return Cramer{C[0] * B[1] - B[0] * C[1], A[0] * C[1] - C[0] * A[1], A[0] * B[1] - B[0] * A[1]};
  };
  const auto H = [&](double theta) {
    const Cramer c = cramer(theta);
    return c.Nc * c.Nc + c.Ns * c.Ns - c.det * c.det;
  };
  std::vector<Eigen::Vector2d> out;
  const int n = 20000;
  const double pi = std::numbers::pi;
  for (int k = 0; k < n; ++k) {
    double a = -pi + 2 * pi * k / n, b = -pi + 2 * pi * (k + 1) / n;
    if (H(a) * H(b) > 0) continue;
    const double ha = H(a);
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (a + b);
      (H(mid) * ha > 0 ? a : b) = mid;
    }
    const Cramer c = cramer(0.5 * (a + b));
    out.emplace_back(0.5 * (a + b), std::atan2(c.Ns / c.det, c.Nc / c.det));
  }
  return out;
}

TEST(AssemblyModes, TorsoAgreesWithEliminationOverTheActuatorSpace) {
  const HybridModel hm = load("torso_2spu1u_table_4_4");
  const Submechanism& torso = *hm.modules[0];
  const double d0 = 240.0656;  // the zero-pose length [mm]
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> stroke(195.0, 284.0);
  int total = 0;
  for (int it = 0; it < 12; ++it) {
    const Eigen::Vector2d d(stroke(rng), stroke(rng));
    const Eigen::Vector2d u = (d - Eigen::Vector2d(d0, d0)) * 1e-3;
    const std::vector<VectorX> modes = torso.assemblyModes(u);
    const std::vector<Eigen::Vector2d> expected = torsoModesByElimination(d);
    ASSERT_EQ(modes.size(), expected.size()) << "d = " << d.transpose() << " mm";
    for (const Eigen::Vector2d& e : expected) {
      double best = 1e9;
      for (const VectorX& y : modes) best = std::min(best, (Eigen::Vector2d(y) - e).cwiseAbs().maxCoeff());
      EXPECT_LT(best, 1e-5) << "mode " << e.transpose() << " rad not found at d = " << d.transpose();
    }
    ModuleState s = torso.createState();
    for (const VectorX& y : modes) {
      torso.closure(y, Eigen::Vector2d::Zero(), s);
      EXPECT_LT(maxAbs(Eigen::Vector2d(s.q[4], s.q[7]) - u), 1e-12);
    }
    total += static_cast<int>(modes.size());
  }
  EXPECT_GT(total, 12);  // more than one mode per input: the set is not trivially the Newton root
  // At the zero pose: the reference configuration first, then pitch −2.90354 rad (the other root
  // of the one equation at θ = 0) and the two of θ = π.
  const std::vector<VectorX> zero = torso.assemblyModes(Eigen::Vector2d::Zero());
  ASSERT_EQ(zero.size(), 4u);
  EXPECT_LT(maxAbs(zero.front()), 1e-12);
}

TEST(AssemblyModes, OtherTypes) {
  // Lambda: both modes (the 1-RRPR's own tests check them against eq. 3.23).
  const HybridModel knee = loadHybridModel(test::modelPath("arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf"),
                                           test::modelPath("spindle/rh5_knee_lambda.yml"));
  const Submechanism& lambda = *knee.modules[0];
  EXPECT_EQ(lambda.assemblyModes(VectorX::Constant(1, 0.01)).size(), 2u);
  // NUMERICAL modules cannot enumerate: a clear error naming the module.
  const HybridModel num = loadHybridModel(test::modelPath("arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf"),
                                          test::modelPath("spindle/rh5_knee_lambda_numerical.yml"));
  try {
    (void)num.modules[0]->assemblyModes(VectorX::Constant(1, 0.01));
    ADD_FAILURE() << "NUMERICAL enumerated its assembly modes";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("knee"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not enumerate"), std::string::npos) << e.what();
  }
  // The ankle: the six modes of §2.2.7 through the interface.
  const HybridModel ankle = load("ankle_2sprr1u_table_4_1");
  const Eigen::Vector2d L0(0.2659683, 0.2659683);
  EXPECT_EQ(ankle.modules[0]->assemblyModes(Eigen::Vector2d(0.221, 0.2283) - L0).size(), 6u);
  EXPECT_TRUE(ankle.modules[0]->assemblyModes(Eigen::Vector2d(0.5, 0.5)).empty());
}

}  // namespace
