// The book-dimension models of models/spindle/book: each analytical module equals its NUMERICAL
// twin (the same URDF, closed by Newton's method on the cut joints) over the ROM, and inverse then
// forward dynamics returns ÿ on the whole model. Also: 2UPS-1U (book ch. 20) loads as the 2-SPU+1U.

#include <gtest/gtest.h>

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
