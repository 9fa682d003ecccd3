// The 3D slider-crank of book §7.1.5 (models/spindle/slider_crank), SU and SS variants: agreement
// with the NUMERICAL twin (SU), the SS variant against the SU one and its loop residual, finite
// differences, both slider roots against the README's dimensions, a rod too short for a full
// turn, topology errors, and the book's trajectory φ = π t² through HybridModel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

#include "spindle/algorithms/kinematics.hpp"
#include "spindle/error.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "spindle/hybrid/hybrid_data.hpp"
#include "spindle/hybrid/hybrid_model.hpp"
#include "spindle/io/submechanism_file.hpp"
#include "spindle/io/urdf.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/registry.hpp"
#include "spindle/submechanisms/slider_crank.hpp"
#include "test_models.hpp"

using namespace spindle;

namespace {

constexpr double kPi = std::numbers::pi;
// The README's dimensions: crank axis ∥ x through (0, 0.03, 0.04), radius 0.05, pin at +z of
// the crank frame, rod 0.2 m, slider on the x axis.
constexpr double kYc = 0.03, kZc = 0.04, kR = 0.05, kL = 0.2;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double maxAbs(const MatrixX& a) { return a.cwiseAbs().maxCoeff(); }

std::string modelFile(const std::string& name) { return test::modelPath("spindle/slider_crank/" + name); }

ModuleSpec moduleOf(const std::string& yml) { return loadSubmechanismFile(modelFile(yml)).modules.at(0); }

std::shared_ptr<const SliderCrankModule> makeModule(const ModuleSpec& spec) {
  const SubmechanismPtr m = createSubmechanism(spec, "test.yml");
  auto a = std::dynamic_pointer_cast<const SliderCrankModule>(m);
  if (!a) throw std::runtime_error("the registry did not build a SliderCrankModule: " + m->typeName());
  return a;
}

Vector3 pinAt(double phi) { return {0.0, kYc - kR * std::sin(phi), kZc + kR * std::cos(phi)}; }
double d0() { return std::sqrt(kL * kL - kYc * kYc - (kZc + kR) * (kZc + kR)); }

// Crank angles over a full turn, sorted so that the NUMERICAL twin's warm start follows them.
std::vector<double> sweep(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  std::vector<double> out(count);
  for (double& x : out) x = u(rng);
  std::sort(out.begin(), out.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  return out;
}

TEST(SliderCrankModule, JointTableAndGeometry) {
  const auto su = makeModule(moduleOf("slider_crank_su.yml"));
  const auto ss = makeModule(moduleOf("slider_crank_ss.yml"));
  EXPECT_EQ(su->typeName(), "3D-SLIDER-CRANK");
  EXPECT_EQ(su->n(), 4);
  EXPECT_EQ(ss->n(), 5);
  EXPECT_EQ(su->m(), 1);
  EXPECT_EQ(su->p(), 1);
  EXPECT_EQ(su->loops(), 1);
  EXPECT_FALSE(su->hasSpin());
  EXPECT_TRUE(ss->hasSpin());
  EXPECT_EQ(ss->spinIndex(), 3);
  EXPECT_EQ(su->sliderIndex(), 3);
  EXPECT_EQ(ss->sliderIndex(), 4);
  EXPECT_TRUE(su->notes().empty());
  ASSERT_EQ(ss->notes().size(), 1U);
  EXPECT_NE(ss->notes()[0].find("idle"), std::string::npos);
  EXPECT_TRUE(su->fullTurn());
  EXPECT_NEAR(su->rodLength(), kL, 1e-15);
  EXPECT_LT(maxAbs(su->createState().q), 1e-15);
  EXPECT_LT(maxAbs(ss->createState().q), 1e-15);
  for (const char* alias : {"1-RSUP", "1-RSSP", "RSUP", "RSSP", "SLIDER_CRANK_3D"}) {
    EXPECT_EQ(classifyModuleType(alias), ModuleKind::Analytical) << alias;
    EXPECT_EQ(canonicalModuleType(alias), "3D-SLIDER-CRANK") << alias;
  }
}

TEST(SliderCrankModule, SliderRootsAreTheSphereLineIntersection) {
  const auto su = makeModule(moduleOf("slider_crank_su.yml"));
  ModuleState s = su->createState();
  for (double phi : sweep(3, 100)) {
    const Vector3 p = pinAt(phi);
    const double x = std::sqrt(kL * kL - p.y() * p.y() - p.z() * p.z());
    const std::vector<double> d = su->sliderPositions(phi);
    ASSERT_EQ(d.size(), 2U);
    EXPECT_NEAR(d[0], x - d0(), 1e-14) << phi;   // the reference branch: slider on +x of the pin
    EXPECT_NEAR(d[1], -x - d0(), 1e-14) << phi;  // the mirror assembly mode
    su->closure(VectorX::Constant(1, phi), VectorX::Zero(1), s);
    EXPECT_EQ(s.q[su->sliderIndex()], d[0]);
    const std::vector<VectorX> modes = su->assemblyModes(VectorX::Constant(1, phi));
    ASSERT_EQ(modes.size(), 1U);
    EXPECT_EQ(modes[0][0], phi);
  }
  su->independentFromActuated(VectorX::Constant(1, 0.7), s);
  EXPECT_EQ(s.y[0], 0.7);
  EXPECT_NEAR(s.q[su->sliderIndex()], std::sqrt(kL * kL - pinAt(0.7).tail<2>().squaredNorm()) - d0(), 1e-14);
}

TEST(SliderCrankModule, SuAgreesWithTheNumericalTwin) {
  const auto su = makeModule(moduleOf("slider_crank_su.yml"));
  const NumericalModule numerical(moduleOf("slider_crank_su_numerical.yml"), "slider_crank_su_numerical.yml");
  EXPECT_EQ(numerical.constraintRows(), 3);
  ModuleState sa = su->createState(), sn = numerical.createState();
  std::mt19937 rng(11);
  double eq = 0.0, eG = 0.0, eg = 0.0;
  for (double phi : sweep(5, 100)) {
    const VectorX y = VectorX::Constant(1, phi), yd = test::randomVector(1, rng);
    su->closure(y, yd, sa);
    numerical.closure(y, yd, sn);
    eq = std::max(eq, maxAbs(sa.q - sn.q));
    eG = std::max(eG, maxAbs(sa.G - sn.G));
    eg = std::max(eg, maxAbs(sa.g - sn.g));
  }
  EXPECT_LT(eq, 1e-10);
  EXPECT_LT(eG, 1e-10);
  EXPECT_LT(eg, 1e-10);
  std::printf("[ 3D-SLIDER-CRANK ] SU vs NUMERICAL over a full turn: |dq| %.1e |dG| %.1e |dg| %.1e\n", eq, eG, eg);
}

TEST(SliderCrankModule, SsMatchesSuAndClosesTheLoop) {
  const auto su = makeModule(moduleOf("slider_crank_su.yml"));
  const auto ss = makeModule(moduleOf("slider_crank_ss.yml"));
  const Model model = loadUrdf(modelFile("slider_crank_ss.urdf"));
  Data data(model);
  const int rod = model.bodyIndex("rod_link"), slider = model.bodyIndex("slider_link");
  // The cut point in the rod frame (world-aligned at q = 0, origin at the pin): B₀ − P₀.
  const Vector3 rod_end(d0(), -kYc, -(kZc + kR));
  ModuleState su_s = su->createState(), ss_s = ss->createState();
  std::mt19937 rng(13);
  double e_su = 0.0, e_loop = 0.0;
  const std::vector<int> map = {0, 1, 2, 4};  // SU coordinates in the SS module
  for (double phi : sweep(7, 100)) {
    const VectorX y = VectorX::Constant(1, phi), yd = test::randomVector(1, rng);
    su->closure(y, yd, su_s);
    ss->closure(y, yd, ss_s);
    for (int k = 0; k < 4; ++k) {
      e_su = std::max({e_su, std::abs(su_s.q[k] - ss_s.q[map[k]]), std::abs(su_s.G(k, 0) - ss_s.G(map[k], 0)),
                       std::abs(su_s.g[k] - ss_s.g[map[k]])});
    }
    EXPECT_EQ(ss_s.q[3], 0.0);
    EXPECT_EQ(ss_s.G(3, 0), 0.0);
    EXPECT_EQ(ss_s.g[3], 0.0);
    // The model's joint order is the URDF's, which is the module's here.
    forwardKinematics(model, data, ss_s.q);
    e_loop = std::max(e_loop, (data.oMi[rod].act(rod_end) - data.oMi[slider].p).norm());
  }
  EXPECT_LT(e_su, 1e-12);
  EXPECT_LT(e_loop, 1e-12);
  std::printf("[ 3D-SLIDER-CRANK ] SS vs SU %.1e, SS loop residual %.1e m\n", e_su, e_loop);
}

void expectFiniteDifferences(const SliderCrankModule& mod) {
  ModuleState s = mod.createState();
  const auto q_of = [&](double phi) {
    mod.closure(VectorX::Constant(1, phi), VectorX::Zero(1), s);
    return VectorX(s.q);
  };
  const auto G_of = [&](double phi) {
    mod.closure(VectorX::Constant(1, phi), VectorX::Zero(1), s);
    return VectorX(s.G.col(0));
  };
  std::mt19937 rng(17);
  double eG = 0.0, eg = 0.0;
  const double h = 1e-5;
  for (double phi : sweep(19, 50)) {
    const double phid = test::randomVector(1, rng)[0];
    const VectorX dq = (q_of(phi + h) - q_of(phi - h)) / (2.0 * h);
    const VectorX dG = (G_of(phi + h) - G_of(phi - h)) / (2.0 * h) * phid * phid;
    mod.closure(VectorX::Constant(1, phi), VectorX::Constant(1, phid), s);
    eG = std::max(eG, maxAbs(s.G.col(0) - dq));
    eg = std::max(eg, maxAbs(s.g - dG));
  }
  EXPECT_LT(eG, 1e-8) << mod.n();
  EXPECT_LT(eg, 1e-7) << mod.n();
}

TEST(SliderCrankModule, FiniteDifferencesBothVariants) {
  expectFiniteDifferences(*makeModule(moduleOf("slider_crank_su.yml")));
  expectFiniteDifferences(*makeModule(moduleOf("slider_crank_ss.yml")));
}

TEST(SliderCrankModule, RodTooShortForAFullTurn) {
  // The slider ball moved to x = 0.02: the rod becomes √(0.02² + 0.03² + 0.09²) = 0.0970 m, shorter
  // than the pin's largest distance from the slider line, |C| + r = 0.1 m (at sin φ = −0.6).
  std::string urdf = readText(modelFile("slider_crank_su.urdf"));
  const std::string origin = "<origin xyz=\"" + std::string("0.1760681686165901 0.0 0.0");
  const auto at = urdf.find(origin);
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, origin.size(), "<origin xyz=\"0.02 0.0 0.0");
  ModuleSpec spec = moduleOf("slider_crank_su.yml");
  spec.file_path = test::writeTempFile("slider_crank_short.urdf", urdf);
  const auto mod = makeModule(spec);
  EXPECT_FALSE(mod->fullTurn());
  ASSERT_EQ(mod->notes().size(), 1U);
  EXPECT_NE(mod->notes()[0].find("full turn"), std::string::npos);
  ModuleState s = mod->createState();
  const double far = std::atan2(-0.6, 0.8);
  EXPECT_TRUE(mod->sliderPositions(far).empty());
  EXPECT_TRUE(mod->assemblyModes(VectorX::Constant(1, far)).empty());
  try {
    mod->closure(VectorX::Constant(1, far), VectorX::Zero(1), s);
    ADD_FAILURE() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("too short"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("slider_crank"), std::string::npos) << e.what();
  }
  // The state stays usable.
  mod->closure(VectorX::Zero(1), VectorX::Zero(1), s);
  EXPECT_LT(maxAbs(s.q), 1e-15);
}

TEST(SliderCrankModule, TopologyErrors) {
  ModuleSpec spec = moduleOf("slider_crank_su.yml");
  spec.spanning_tree = {"crank", "rod_b1", "slider"};
  EXPECT_THROW(createSubmechanism(spec, "test.yml"), ModelError);
  spec = moduleOf("slider_crank_su.yml");
  spec.active = {"slider"};
  EXPECT_THROW(createSubmechanism(spec, "test.yml"), ModelError);
  spec = moduleOf("slider_crank_su.yml");
  spec.independent = {"rod_b1"};
  spec.active = {"rod_b1"};
  EXPECT_THROW(createSubmechanism(spec, "test.yml"), ModelError);
}

// The book's input, φ = π t² for 1 s in 100 steps.
TEST(SliderCrankHybrid, BookTrajectoryInverseAndForwardDynamics) {
  const HybridModel hm = loadHybridModel(modelFile("slider_crank_su.urdf"), modelFile("slider_crank_su.yml"));
  const HybridModel hn = loadHybridModel(modelFile("slider_crank_su.urdf"), modelFile("slider_crank_su_numerical.yml"));
  const HybridModel hs = loadHybridModel(modelFile("slider_crank_ss.urdf"), modelFile("slider_crank_ss.yml"));
  ASSERT_EQ(hm.moduleCount(), 1);
  EXPECT_EQ(hm.modules[0]->typeName(), "3D-SLIDER-CRANK");
  EXPECT_EQ(hn.modules[0]->typeName(), "NUMERICAL");
  EXPECT_EQ(hm.m, 1);
  EXPECT_EQ(hs.n(), 5);
  HybridData hd(hm), nd(hn), sd(hs);
  double e_tau = 0.0, e_rt = 0.0, e_rt_ss = 0.0, tau_max = 0.0;
  for (int k = 0; k <= 100; ++k) {
    const double t = k / 100.0;
    const VectorX y = VectorX::Constant(1, kPi * t * t), yd = VectorX::Constant(1, 2.0 * kPi * t),
                  ydd = VectorX::Constant(1, 2.0 * kPi);
    inverseDynamics(hm, hd, y, yd, ydd);
    const VectorX tau_u = hd.tau_u;
    tau_max = std::max(tau_max, std::abs(tau_u[0]));
    inverseDynamics(hn, nd, y, yd, ydd);
    e_tau = std::max(e_tau, std::abs(nd.tau_u[0] - tau_u[0]));
    forwardDynamics(hm, hd, y, yd, tau_u);
    e_rt = std::max(e_rt, std::abs(hd.ydd[0] - ydd[0]) / ydd[0]);
    inverseDynamics(hs, sd, y, yd, ydd);
    const VectorX tau_s = sd.tau_u;
    forwardDynamics(hs, sd, y, yd, tau_s);
    e_rt_ss = std::max(e_rt_ss, std::abs(sd.ydd[0] - ydd[0]) / ydd[0]);
  }
  EXPECT_GT(tau_max, 1e-3);  // the test exercises a real torque
  EXPECT_LT(e_tau, 1e-9 * tau_max);
  EXPECT_LT(e_rt, 1e-9);
  EXPECT_LT(e_rt_ss, 1e-9);
  std::printf("[ 3D-SLIDER-CRANK ] phi = pi t^2: max |tau| %.4f N m, SU vs NUMERICAL %.1e, ID->FD SU %.1e SS %.1e\n",
              tau_max, e_tau, e_rt, e_rt_ss);
}

}  // namespace
