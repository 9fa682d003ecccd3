// The analytical 3-RUS orientation mechanism (models/spindle/rus3: three R-U-S legs around a
// central spherical joint): agreement with the NUMERICAL twin of the same URDF (spherical cut
// joints at the rod ends), finite differences, the forward map and its assembly modes, workspace
// errors, topology errors, the registry's aliases, and the whole model through HybridModel.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include "spindle/error.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "spindle/hybrid/hybrid_data.hpp"
#include "spindle/hybrid/hybrid_model.hpp"
#include "spindle/io/submechanism_file.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/registry.hpp"
#include "spindle/submechanisms/rus3.hpp"
#include "test_models.hpp"
#include "twin_checks.hpp"

using namespace spindle;

// gtest's assertion macros count as branches of each test body, and the tests print their measured
// accuracies with printf, as the other module tests do.
// NOLINTBEGIN(readability-function-cognitive-complexity, cppcoreguidelines-pro-type-vararg)
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// The orientations the tests sample: every central angle within ±kReach of the reference.
constexpr double kReach = 25.0 * kDeg;

double maxAbs(const MatrixX& a) { return a.cwiseAbs().maxCoeff(); }

std::string modelFile(const std::string& name) { return test::modelPath("spindle/rus3/" + name); }

ModuleSpec moduleOf(const std::string& yml) { return loadSubmechanismFile(modelFile(yml)).modules.at(0); }

std::shared_ptr<const Rus3Module> makeRus(const ModuleSpec& spec) {
  const SubmechanismPtr m = createSubmechanism(spec, "test.yml");
  auto a = std::dynamic_pointer_cast<const Rus3Module>(m);
  if (!a) {
    std::string why = m->typeName();
    for (const std::string& n : m->notes()) why += "; " + n;
    throw std::runtime_error("the registry did not build a Rus3Module: " + why);
  }
  return a;
}

Vector3 randomOrientation(std::mt19937& rng, double reach = kReach) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Vector3(reach * u(rng), reach * u(rng), reach * u(rng));
}

VectorX sampleOrientation(std::mt19937& rng) { return randomOrientation(rng); }

test::ActuatorMaps actuatorMaps(const Rus3Module& rus) {
  return {[&rus](const VectorX& y) { return VectorX(rus.actuated(y)); },
          [&rus](const VectorX& y) { return MatrixX(rus.actuatorJacobian(y)); }};
}

TEST(Rus3Module, JointTableAndGeometry) {
  const auto rus = makeRus(moduleOf("rus3_wrist.yml"));
  EXPECT_EQ(rus->typeName(), "3-RUS");
  EXPECT_EQ(rus->n(), 12);
  EXPECT_EQ(rus->m(), 3);
  EXPECT_EQ(rus->p(), 3);
  EXPECT_EQ(rus->loops(), 3);
  EXPECT_TRUE(rus->notes().empty());
  EXPECT_EQ(rus->platformLink(), "platform");
  EXPECT_EQ(rus->baseLink(), "base");
  const ModuleState s = rus->createState();
  EXPECT_LT(maxAbs(s.q), 1e-12);
  // The README's dimensions: the platform points at 6.0, 5.5, 6.5 cm from the centre (0.12 m above
  // the base), at azimuths 0°, 125°, 235° and heights 0, −1, +0.8 cm; cranks of 6.0, 6.5, 5.5 cm.
  const std::array<double, 3> radius = {0.060, 0.055, 0.065};
  const std::array<double, 3> azimuth = {0.0, 125.0, 235.0};
  const std::array<double, 3> height = {0.0, -0.010, 0.008};
  const std::array<double, 3> crank = {0.060, 0.065, 0.055};
  for (int i = 0; i < 3; ++i) {
    const double phi = azimuth[i] * kDeg;
    const Vector3 p(radius[i] * std::cos(phi), radius[i] * std::sin(phi), height[i]);
    EXPECT_LT((rus->leg(i).p - p).norm(), 1e-12) << i;
    EXPECT_NEAR(rus->leg(i).X1.p.norm(), crank[i], 1e-12) << i;
  }
  // A pure rotation: the platform origin (the ball's centre) stays where it is.
  std::mt19937 rng(3);
  for (int it = 0; it < 10; ++it) {
    EXPECT_LT((rus->platformPose(randomOrientation(rng)).p - Vector3(0, 0, 0.12)).norm(), 1e-15);
  }
  const double c0 = rus->inverseConditionNumber(Vector3::Zero());
  EXPECT_GT(c0, 0.2);
  double c_min = 1.0;
  for (int it = 0; it < 200; ++it) c_min = std::min(c_min, rus->inverseConditionNumber(randomOrientation(rng)));
  EXPECT_GT(c_min, 0.02);
  std::printf("[ 3-RUS ] inverse condition number of A: %.4f at q = 0, >= %.4f within ±25°\n", c0, c_min);
}

TEST(Rus3Module, AgreesWithTheNumericalTwin) {
  const auto rus = makeRus(moduleOf("rus3_wrist.yml"));
  const NumericalModule numerical(moduleOf("rus3_wrist_numerical.yml"), "rus3_wrist_numerical.yml");
  EXPECT_EQ(numerical.constraintRows(), 9);
  std::mt19937 rng(7);
  const test::TwinErrors e = test::compareWithNumericalTwin(*rus, numerical, sampleOrientation, 200, rng);
  EXPECT_LT(e.residual, 1e-12);
  EXPECT_LT(e.q, 1e-10);
  EXPECT_LT(e.G, 1e-10);
  EXPECT_LT(e.g, 1e-10);
  std::printf("[ 3-RUS ] vs NUMERICAL (200 orientations within ±25°): max |dq| = %.2e, |dG| = %.2e, |dg| = %.2e\n", e.q,
              e.G, e.g);
}

TEST(Rus3Module, DerivativesMatchFiniteDifferences) {
  const auto rus = makeRus(moduleOf("rus3_wrist.yml"));
  std::mt19937 rng(11);
  const test::DerivativeErrors e = test::compareWithFiniteDifferences(*rus, sampleOrientation, 50, rng);
  EXPECT_LT(e.G, 1e-9);
  EXPECT_LT(e.g, 1e-8);
  std::printf("[ 3-RUS ] vs finite differences: max |dG| = %.2e, |dg| = %.2e\n", e.G, e.g);
}

TEST(Rus3Module, ForwardMapRoundTrip) {
  const auto rus = makeRus(moduleOf("rus3_wrist.yml"));
  std::mt19937 rng(17);
  // Warm start a few degrees off, as from the previous control step.
  const test::RoundTripErrors e = test::forwardMapRoundTrips(
      *rus, actuatorMaps(*rus), sampleOrientation,
      [](const VectorX& y, std::mt19937& r) { return VectorX(y + randomOrientation(r, 5.0 * kDeg)); }, 200, rng);
  EXPECT_LT(e.jacobian, 1e-12);
  EXPECT_LT(e.y, 1e-10);
  EXPECT_LT(e.u, 1e-12);
  std::printf("[ 3-RUS ] u -> y -> u: max |dy| = %.2e, |du| = %.2e rad\n", e.y, e.u);
}

TEST(Rus3Module, ForwardMapFollowsTheBranchOfThePreviousState) {
  // Along a smooth motion, each solve warm-started from the last stays on that motion's mode.
  const auto rus = makeRus(moduleOf("rus3_wrist.yml"));
  ModuleState s = rus->createState();
  double ey = 0.0;
  for (int k = 0; k <= 400; ++k) {
    const double t = 2.5e-3 * k;
    const Vector3 y(0.4 * std::sin(2.0 * t), 0.35 * std::sin(3.0 * t + 1.0), 0.4 * std::sin(1.5 * t + 2.0));
    rus->independentFromActuated(rus->actuated(y), s);
    ey = std::max(ey, maxAbs(s.y - y));
  }
  EXPECT_LT(ey, 1e-10);
}

// Loose limits: the assembly modes of the mechanism itself, not cut by the URDF's joint limits.
Rus3Options looseOptions(int seeds) {
  Rus3Options o;
  o.enforce_leg_limits = false;
  o.seed_grid = seeds;
  return o;
}

TEST(Rus3Module, AssemblyModes) {
  const ModuleSpec spec = moduleOf("rus3_wrist.yml");
  const auto rus = makeRus(spec);
  const Rus3Module loose(spec, "test.yml", looseOptions(16));
  std::mt19937 rng(23);
  int total = 0;
  int most = 0;
  for (int it = 0; it < 6; ++it) {
    // The first: an orientation whose crank angles have more modes than the reference's.
    const Vector3 y = it == 0 ? Vector3(-0.3, 0.35, 0.4) : randomOrientation(rng);
    const Vector3 u = rus->actuated(y);
    for (const Rus3Module* mod : {rus.get(), &loose}) {
      const std::vector<Vector3> modes = mod->forwardSolutions(u);
      ASSERT_FALSE(modes.empty());
      // The physical solution is one of them, the one nearest the reference (its orientation).
      const Matrix3 R = mod->platformPose(y).R;
      const bool has = std::any_of(modes.begin(), modes.end(),
                                   [&](const Vector3& m) { return maxAbs(mod->platformPose(m).R - R) < 1e-9; });
      EXPECT_TRUE(has) << "u = " << u.transpose();
      for (std::size_t a = 0; a < modes.size(); ++a) {
        EXPECT_LT(maxAbs(mod->actuated(modes[a]) - u), 1e-10);
        for (std::size_t b = 0; b < a; ++b) {
          EXPECT_GT(maxAbs(mod->platformPose(modes[a]).R - mod->platformPose(modes[b]).R), 1e-6);
        }
      }
      // A coarser and a finer grid agree on the count.
      const std::vector<Vector3> fine = mod->forwardSolutions(u, 24);
      EXPECT_EQ(fine.size(), modes.size()) << "u = " << u.transpose();
      total += static_cast<int>(modes.size());
      most = std::max(most, static_cast<int>(modes.size()));
    }
    // The forward map keeps the mode of its warm start: from 1° off each mode it returns that one.
    ModuleState s = rus->createState();
    for (const Vector3& m : rus->forwardSolutions(u)) {
      rus->closure(VectorX(m + Vector3::Constant(1.0 * kDeg)), VectorX::Zero(3), s);
      rus->independentFromActuated(u, s);
      EXPECT_LT(maxAbs(s.y - m), 1e-10) << "mode " << m.transpose();
    }
    // The interface returns the same.
    const std::vector<VectorX> via = rus->assemblyModes(u);
    ASSERT_EQ(via.size(), rus->forwardSolutions(u).size());
  }
  std::printf("[ 3-RUS ] assembly modes of 6 u (limited, loose): %d in all, at most %d\n", total, most);
  EXPECT_GT(most, 2);
  EXPECT_TRUE(rus->forwardSolutions(Vector3::Constant(3.0)).empty());
}

TEST(Rus3Module, OutOfWorkspaceThrowsAndKeepsTheState) {
  const ModuleSpec spec = moduleOf("rus3_wrist.yml");
  const auto rus = makeRus(spec);
  ModuleState s = rus->createState();
  const Vector3 y0(0.1, -0.05, 0.2);
  rus->closure(y0, Vector3::Constant(0.3), s);
  const VectorX y = s.y;
  const VectorX q = s.q;
  const MatrixX G = s.G;
  const auto unchanged = [&] { return s.y == y && s.q == q && s.G == G; };
  const auto expectNumericalError = [&](const auto& call, const std::string& reason) {
    try {
      call();
      ADD_FAILURE() << "expected NumericalError containing '" << reason << "'";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find(spec.label()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
    EXPECT_TRUE(unchanged());
  };
  // Tipped by 90°: the legs cannot follow.
  const Vector3 far(std::numbers::pi / 2, 0.0, 0.0);
  expectNumericalError([&] { rus->closure(far, Vector3::Zero(), s); }, "outside the workspace");
  expectNumericalError([&] { rus->actuated(far); }, "leg ");
  expectNumericalError([&] { rus->closure(Vector3::Constant(std::nan("")), Vector3::Zero(), s); }, "not finite");
  expectNumericalError([&] { rus->independentFromActuated(Vector3::Constant(1.1), s); }, "actuator values");
  expectNumericalError([&] { rus->independentFromActuated(Vector3(3.0, 0.0, 0.0), s); }, "actuator values");
  expectNumericalError([&] { rus->assemblyModes(VectorX::Zero(2)); }, "3 finite actuator values");
  // An orientation where a crank (without the limit checks) has passed its ±1.2 rad limit while
  // the legs still reach: outside the workspace with the checks.
  const Rus3Module loose(spec, "test.yml", looseOptions(8));
  std::mt19937 rng(5);
  Vector3 turn = Vector3::Zero();
  for (int it = 0; it < 10000 && loose.actuated(turn).cwiseAbs().maxCoeff() <= 1.2; ++it) {
    const Vector3 t = randomOrientation(rng, 40.0 * kDeg);
    Vector3 u;
    try {
      u = loose.actuated(t);
    } catch (const NumericalError&) {
      continue;
    }
    if (u.cwiseAbs().maxCoeff() > 1.2) turn = t;
  }
  ASSERT_GT(loose.actuated(turn).cwiseAbs().maxCoeff(), 1.2);
  expectNumericalError([&] { rus->closure(turn, Vector3::Zero(), s); }, "would leave its joint limits");
  const Vector3 y1(-0.1, 0.15, -0.2);
  rus->independentFromActuated(rus->actuated(y1), s);
  EXPECT_LT(maxAbs(s.y - y1), 1e-10);
}

TEST(Rus3Module, RegistryAliasesAndTopologyErrors) {
  const ModuleSpec good = moduleOf("rus3_wrist.yml");
  for (const char* alias : {"3-RUS", "3RUS", "3-RUS+1S", "3RUS+1S"}) {
    ModuleSpec s = good;
    s.type = alias;
    EXPECT_EQ(classifyModuleType(alias), ModuleKind::Analytical) << alias;
    EXPECT_EQ(canonicalModuleType(alias), "3-RUS") << alias;
    EXPECT_EQ(makeRus(s)->typeName(), "3-RUS") << alias;
  }
  // HyRoDyn's 3RUS2 stays the ACTIVE ANKLE.
  EXPECT_EQ(canonicalModuleType("3RUS2"), "3-R[2-SS]");
  const auto expectModelError = [&](const ModuleSpec& spec, const std::string& reason) {
    try {
      makeRus(spec);
      ADD_FAILURE() << "expected ModelError containing '" << reason << "'";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(good.label()), std::string::npos) << e.what();
    }
  };
  ModuleSpec s = good;
  s.active[1] = "leg2_u1";
  expectModelError(s, "is not the crank of a leg");
  s = good;
  s.spanning_tree.pop_back();
  expectModelError(s, "12 spanning-tree joints");
  s = good;
  s.independent.pop_back();
  expectModelError(s, "three independent joints");
  // U revolutes with separate origins: the topology fits, the closed form does not; the registry
  // closes it numerically (spherical cuts at the rod-end links) with a note.
  std::ifstream in(modelFile("rus3_wrist.urdf"));
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  const std::string key = "<joint name=\"leg2_u2\" type=\"revolute\">\n    <origin xyz=\"0.0 0.0 0.0\"";
  const std::size_t at = urdf.find(key);
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, key.size(), "<joint name=\"leg2_u2\" type=\"revolute\">\n    <origin xyz=\"0.002 0.0 0.0\"");
  s = good;
  s.file_path = test::writeTempFile("spindle_rus3_u_offset.urdf", urdf);
  const SubmechanismPtr m = createSubmechanism(s, "test.yml");
  EXPECT_EQ(m->typeName(), "NUMERICAL");
  ASSERT_EQ(m->notes().size(), 1U);
  EXPECT_NE(m->notes()[0].find("do not share their origin"), std::string::npos) << m->notes()[0];
  ModuleState st = m->createState();
  m->closure(VectorX::Constant(3, 0.05), VectorX::Zero(3), st);
  EXPECT_LT(maxAbs(dynamic_cast<const NumericalModule&>(*m).residual(st.q)), 1e-10);
}

TEST(Rus3Hybrid, LoadsAndRoundTripsTheDynamics) {
  const HybridModel hm = loadHybridModel(modelFile("rus3_wrist.urdf"), modelFile("rus3_wrist.yml"));
  const HybridModel hn = loadHybridModel(modelFile("rus3_wrist.urdf"), modelFile("rus3_wrist_numerical.yml"));
  EXPECT_EQ(hm.n(), 12);
  EXPECT_EQ(hm.m, 3);
  EXPECT_EQ(hm.p, 3);
  EXPECT_EQ(hm.loops, 3);
  EXPECT_TRUE(hm.warnings.empty()) << hm.warnings.front();
  HybridData hd(hm);
  HybridData nd(hn);
  std::mt19937 rng(31);
  double e_rt = 0.0;
  double e_tau = 0.0;
  for (int trial = 0; trial < 30; ++trial) {
    const VectorX y = randomOrientation(rng);
    const VectorX yd = test::randomVector(3, rng);
    const VectorX ydd = test::randomVector(3, rng);
    inverseDynamics(hm, hd, y, yd, ydd);
    const VectorX tau_u = hd.tau_u;
    inverseDynamics(hn, nd, y, yd, ydd);
    e_tau = std::max(e_tau, test::relErr(nd.tau_u, tau_u));
    forwardDynamics(hm, hd, y, yd, tau_u);
    e_rt = std::max(e_rt, test::relErr(hd.ydd, ydd));
  }
  EXPECT_LT(e_rt, 1e-9);
  EXPECT_LT(e_tau, 1e-9);
  std::printf("[ 3-RUS ] hybrid: inverse then forward dynamics rel. |dydd| = %.2e; tau_u vs NUMERICAL %.2e\n", e_rt,
              e_tau);
}

}  // namespace
// NOLINTEND(readability-function-cognitive-complexity, cppcoreguidelines-pro-type-vararg)
