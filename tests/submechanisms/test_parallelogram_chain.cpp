// PARALLELOGRAMCHAIN: a chain of planar four-bars closed in closed form, on spindle's own double
// parallelogram (models/spindle/parallelogram) and on fixtures derived from it: agreement with the
// NUMERICAL twin, finite differences, the exact parallelogram's linear map, load and workspace errors,
// and the hybrid dynamics round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "spindle/error.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "spindle/hybrid/hybrid_data.hpp"
#include "spindle/hybrid/hybrid_model.hpp"
#include "spindle/io/submechanism_file.hpp"
#include "spindle/submechanisms/parallelogram_chain.hpp"
#include "spindle/submechanisms/registry.hpp"
#include "test_models.hpp"

using namespace spindle;

namespace {

const char* const kDir = "spindle/parallelogram/";

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string replaceOnce(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("fixture: '" + from + "' not in the URDF");
  text.replace(at, from.size(), to);
  return text;
}

std::string modelUrdf() { return test::modelPath(std::string(kDir) + "double_parallelogram.urdf"); }

ModuleSpec specOf(const std::string& yml, const std::string& urdf = "") {
  ModuleSpec spec = loadSubmechanismFile(test::modelPath(std::string(kDir) + yml)).modules.at(0);
  if (!urdf.empty()) spec.file_path = urdf;
  return spec;
}

// The model with both loops made non-parallelogram four-bars: loop 1's rocker pivot moved 2 cm
// along x (rocker 0.28 m against a 0.30 m crank), loop 2's cut raised 2 cm (rocker 0.10 m, coupler
// 0.1513 m). The tip links still meet at q = 0.
std::string fourBarUrdf() {
  std::string t = readFile(modelUrdf());
  t = replaceOnce(t, "<origin xyz=\"0 0 -0.06\" rpy=\"0 0 0\"/>\n    <axis",
                  "<origin xyz=\"0.02 0 -0.06\" rpy=\"0 0 0\"/>\n    <axis");
  t = replaceOnce(t, "<origin xyz=\"0.30 0 0\" rpy=\"0 0 0\"/>\n  </joint>",
                  "<origin xyz=\"0.28 0 0\" rpy=\"0 0 0\"/>\n  </joint>");
  t = replaceOnce(t, "<origin xyz=\"-0.15 0 0\"", "<origin xyz=\"-0.15 0 0.02\"");
  t = replaceOnce(t, "<origin xyz=\"0 0 0.08\" rpy=\"0 0 0\"/>\n  </joint>\n</robot>",
                  "<origin xyz=\"0 0 0.10\" rpy=\"0 0 0\"/>\n  </joint>\n</robot>");
  return test::writeTempFile("parallelogram_four_bar.urdf", t);
}

struct Pair {
  SubmechanismPtr analytical, numerical;
};

Pair modules(const std::string& urdf = "") {
  return {createSubmechanism(specOf("double_parallelogram.yml", urdf), "test.yml"),
          createSubmechanism(specOf("double_parallelogram_numerical.yml", urdf), "test_numerical.yml")};
}

VectorX vec1(double x) { return VectorX::Constant(1, x); }

// Sorted, so that the NUMERICAL twin's warm start follows one branch.
std::vector<double> sortedAngles(int count, double range, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-range, range);
  std::vector<double> out(count);
  for (double& x : out) x = d(rng);
  std::sort(out.begin(), out.end());
  return out;
}

void expectMatchesTwin(const Pair& p, double range) {
  ModuleState sa = p.analytical->createState();
  ModuleState sn = p.numerical->createState();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> rate(-2.0, 2.0);
  double worst = 0.0;
  for (double y : sortedAngles(100, range, 11)) {
    const VectorX yd = vec1(rate(rng));
    p.analytical->closure(vec1(y), yd, sa);
    p.numerical->closure(vec1(y), yd, sn);
    worst = std::max({worst, (sa.q - sn.q).cwiseAbs().maxCoeff(), (sa.G - sn.G).cwiseAbs().maxCoeff(),
                      (sa.g - sn.g).cwiseAbs().maxCoeff()});
    EXPECT_LT((sa.q - sn.q).cwiseAbs().maxCoeff(), 1e-10) << "y = " << y;
    EXPECT_LT((sa.G - sn.G).cwiseAbs().maxCoeff(), 1e-10) << "y = " << y;
    EXPECT_LT((sa.g - sn.g).cwiseAbs().maxCoeff(), 1e-10) << "y = " << y;
  }
  std::printf("worst |analytical - numerical| over q, G, g: %.3g\n", worst);
}

void expectFiniteDifferences(const Submechanism& mod, double range) {
  ModuleState s = mod.createState();
  ModuleState sp = mod.createState();
  ModuleState sm = mod.createState();
  const double h = 1e-6;
  for (double y : sortedAngles(30, range, 5)) {
    const double yd = 0.7;
    mod.closure(vec1(y), vec1(yd), s);
    mod.closure(vec1(y + h), vec1(yd), sp);
    mod.closure(vec1(y - h), vec1(yd), sm);
    const VectorX G_fd = (sp.q - sm.q) / (2.0 * h);
    EXPECT_LT((s.G.col(0) - G_fd).cwiseAbs().maxCoeff(), 1e-8) << "y = " << y;
    // g = Ġ ẏ = (∂G/∂y) ẏ².
    const VectorX g_fd = (sp.G.col(0) - sm.G.col(0)) / (2.0 * h) * yd * yd;
    EXPECT_LT((s.g - g_fd).cwiseAbs().maxCoeff(), 1e-7) << "y = " << y;
  }
}

}  // namespace

TEST(ParallelogramChain, LoadsTwoLoopsThroughTheRegistry) {
  const Pair p = modules();
  EXPECT_EQ(p.analytical->typeName(), "PARALLELOGRAMCHAIN");
  EXPECT_EQ(p.analytical->n(), 5);
  EXPECT_EQ(p.analytical->m(), 1);
  EXPECT_EQ(p.analytical->p(), 1);
  EXPECT_EQ(p.analytical->loops(), 2);
  const auto* chain = dynamic_cast<const ParallelogramChainModule*>(p.analytical.get());
  ASSERT_NE(chain, nullptr);
  ASSERT_EQ(chain->loopBranches().size(), 2U);
  const std::vector<std::string> implemented = implementedAnalyticalTypes();
  EXPECT_NE(std::find(implemented.begin(), implemented.end(), "PARALLELOGRAMCHAIN"), implemented.end());
}

TEST(ParallelogramChain, MatchesNumericalTwin) { expectMatchesTwin(modules(), 1.2); }

TEST(ParallelogramChain, FourBarMatchesNumericalTwin) { expectMatchesTwin(modules(fourBarUrdf()), 0.4); }

TEST(ParallelogramChain, FiniteDifferences) {
  expectFiniteDifferences(*modules().analytical, 1.2);
  expectFiniteDifferences(*modules(fourBarUrdf()).analytical, 0.4);
}

// The exact parallelogram: shoulder_rod = y, elbow = −y, arm_pivot = −y, plate_pivot = y (README.md).
TEST(ParallelogramChain, ExactParallelogramIsLinear) {
  const SubmechanismPtr mod = modules().analytical;
  ModuleState s = mod->createState();
  const Eigen::Matrix<double, 5, 1> sign(1.0, 1.0, -1.0, -1.0, 1.0);  // spanning-tree order of the YAML
  for (double y : sortedAngles(100, 1.2, 17)) {
    mod->closure(vec1(y), vec1(1.3), s);
    EXPECT_LT((s.q - sign * y).cwiseAbs().maxCoeff(), 1e-14) << "y = " << y;
    EXPECT_LT((s.G.col(0) - sign).cwiseAbs().maxCoeff(), 1e-14) << "y = " << y;
    // g is zero analytically; the 2×2 solves leave round-off of a few ulps of ẏ² (measured ≤ 3.3e-14).
    EXPECT_LT(s.g.cwiseAbs().maxCoeff(), 1e-13) << "y = " << y;
  }
}

TEST(ParallelogramChain, ActuatedCrankIsIndependent) {
  const SubmechanismPtr mod = modules(fourBarUrdf()).analytical;
  const std::vector<VectorX> modes = mod->assemblyModes(vec1(0.3));
  ASSERT_EQ(modes.size(), 1U);
  EXPECT_EQ(modes[0][0], 0.3);
  ModuleState s = mod->createState();
  mod->independentFromActuated(vec1(-0.25), s);
  EXPECT_EQ(s.y[0], -0.25);
  EXPECT_EQ(s.q[0], -0.25);
  EXPECT_LT(std::abs(s.Gu(0, 0) - 1.0), 1e-15);
}

// In the four-bar fixture, the crank at y = −π/2 puts the crank pin 0.361 m from the rocker pivot,
// beyond coupler + rocker = 0.34 m.
TEST(ParallelogramChain, CrankAngleThatCannotCloseIsANumericalError) {
  const SubmechanismPtr mod = modules(fourBarUrdf()).analytical;
  ModuleState s = mod->createState();
  try {
    mod->closure(vec1(-1.5707963267948966), vec1(0.0), s);
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("module 'shoulder (double_parallelogram)'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot close"), std::string::npos) << e.what();
  }
  EXPECT_THROW(mod->closure(vec1(std::nan("")), vec1(0.0), s), NumericalError);
  mod->closure(vec1(0.1), vec1(0.0), s);  // still usable
  EXPECT_TRUE(s.q.allFinite());
}

TEST(ParallelogramChain, NonParallelAxisIsAModelError) {
  // Tilt the rocker 'shoulder_rod' axis.
  std::string bad = readFile(modelUrdf());
  const std::size_t at = bad.find("<joint name=\"shoulder_rod\"");
  bad.replace(bad.find("<axis xyz=\"0 1 0\"/>", at), 19, "<axis xyz=\"0.1 1 0\"/>");
  const std::string file = test::writeTempFile("parallelogram_tilted.urdf", bad);
  try {
    createSubmechanism(specOf("double_parallelogram.yml", file), "test.yml");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("parallelogram_tilted.urdf"), std::string::npos) << w;
    EXPECT_NE(w.find("module 'shoulder (double_parallelogram)'"), std::string::npos) << w;
    EXPECT_NE(w.find("'shoulder_rod'"), std::string::npos) << w;
    EXPECT_NE(w.find("not parallel"), std::string::npos) << w;
  }
}

TEST(ParallelogramChain, CutLinksThatDoNotMeetAreAModelError) {
  const std::string bad = replaceOnce(readFile(modelUrdf()), "<origin xyz=\"-0.15 0 0\"", "<origin xyz=\"-0.14 0 0\"");
  const std::string file = test::writeTempFile("parallelogram_open.urdf", bad);
  try {
    createSubmechanism(specOf("double_parallelogram.yml", file), "test.yml");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("parallelogram_open.urdf"), std::string::npos) << w;
    EXPECT_NE(w.find("no four-bar loop"), std::string::npos) << w;
    EXPECT_NE(w.find("no frame of link 'forearm_bar' meets a frame of link 'short_rod'"), std::string::npos) << w;
  }
}

TEST(ParallelogramChain, LayoutThatIsNotAChainOfFourBarsIsAModelError) {
  // 'arm_pivot' moved from the upper arm to the base: loop 2 has no rocker on its ground.
  std::string bad = readFile(modelUrdf());
  const std::size_t at = bad.find("<joint name=\"arm_pivot\"");
  bad.replace(bad.find("<parent link=\"upper_arm\"/>", at), 26, "<parent link=\"base\"/>");
  const std::string file = test::writeTempFile("parallelogram_not_chain.urdf", bad);
  try {
    createSubmechanism(specOf("double_parallelogram.yml", file), "test.yml");
    FAIL() << "no error";
  } catch (const ModelError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("parallelogram_not_chain.urdf"), std::string::npos) << w;
    EXPECT_NE(w.find("not a chain of four-bars"), std::string::npos) << w;
  }
  // The actuator must be the crank.
  ModuleSpec spec = specOf("double_parallelogram.yml");
  spec.active = {"elbow"};
  EXPECT_THROW(createSubmechanism(spec, "test.yml"), ModelError);
}

TEST(ParallelogramChain, HybridInverseThenForwardDynamics) {
  for (const char* yml : {"double_parallelogram.yml", "double_parallelogram_numerical.yml"}) {
    const HybridModel hm = loadHybridModel(modelUrdf(), test::modelPath(std::string(kDir) + yml));
    HybridData hd(hm);
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    for (double yv : sortedAngles(10, 1.1, 23)) {
      const VectorX y = vec1(yv), yd = vec1(2.0 * d(rng)), ydd = vec1(5.0 * d(rng));
      inverseDynamics(hm, hd, y, yd, ydd);
      const VectorX tau_u = hd.tau_u;
      forwardDynamics(hm, hd, y, yd, tau_u);
      EXPECT_LT(std::abs(hd.ydd[0] - ydd[0]), 1e-9 * std::max(1.0, std::abs(ydd[0]))) << yml << " y = " << yv;
    }
  }
}
