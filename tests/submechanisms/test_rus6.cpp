// The analytical 6-RUS Stewart–Gough platform (models/spindle/stewart_rus, rotary actuated as
// CHARLIE's spine): agreement with the NUMERICAL twin of the same URDF (spherical cut joints at
// the rod ends), finite differences, the forward map, workspace errors, topology errors, and the
// whole model through HybridModel.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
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
#include "spindle/submechanisms/rus6.hpp"
#include "test_models.hpp"
#include "twin_checks.hpp"

using namespace spindle;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double maxAbs(const MatrixX& a) { return a.cwiseAbs().maxCoeff(); }

std::string modelFile(const std::string& name) { return test::modelPath("spindle/stewart_rus/" + name); }

ModuleSpec moduleOf(const std::string& yml) { return loadSubmechanismFile(modelFile(yml)).modules.at(0); }

std::shared_ptr<const Rus6Module> makeRus(const ModuleSpec& spec) {
  const SubmechanismPtr m = createSubmechanism(spec, "test.yml");
  auto a = std::dynamic_pointer_cast<const Rus6Module>(m);
  if (!a) {
    std::string why = m->typeName();
    for (const std::string& n : m->notes()) why += "; " + n;
    throw std::runtime_error("the registry did not build a Rus6Module: " + why);
  }
  return a;
}

// A pose within ±2 cm and ±10° of the reference (y = x, y, z, roll, pitch, yaw).
Vector6 randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector6 y;
  for (int i = 0; i < 3; ++i) y[i] = 0.02 * u(rng);
  for (int i = 3; i < 6; ++i) y[i] = 10.0 * kDeg * u(rng);
  return y;
}

VectorX samplePose(std::mt19937& rng) { return randomPose(rng); }

test::ActuatorMaps actuatorMaps(const Rus6Module& m) {
  return {[&m](const VectorX& y) { return VectorX(m.actuated(y)); },
          [&m](const VectorX& y) { return MatrixX(m.actuatorJacobian(y)); }};
}

TEST(Rus6Module, JointTableAndGeometry) {
  const auto rus = makeRus(moduleOf("stewart_6rus.yml"));
  EXPECT_EQ(rus->typeName(), "6-RUS");
  EXPECT_EQ(rus->n(), 24);
  EXPECT_EQ(rus->m(), 6);
  EXPECT_EQ(rus->p(), 6);
  EXPECT_EQ(rus->loops(), 6);
  EXPECT_TRUE(rus->notes().empty());
  const ModuleState s = rus->createState();
  EXPECT_LT(maxAbs(s.q), 1e-12);
  // The README's dimensions: cranks at 0.15 m radius, 120° k ± 20°, platform points at 0.10 m,
  // 120° k ± 10°, 0.20 m above the base, 12 cm crank arms.
  for (int i = 0; i < 6; ++i) {
    const double k = i / 2, sgn = i % 2 == 0 ? -1.0 : 1.0;
    const double tb = (120.0 * k + 20.0 * sgn) * kDeg, tp = (120.0 * k + 10.0 * sgn) * kDeg;
    EXPECT_LT((rus->leg(i).a - Vector3(0.15 * std::cos(tb), 0.15 * std::sin(tb), 0.0)).norm(), 1e-12) << i;
    EXPECT_LT((rus->leg(i).p - Vector3(0.10 * std::cos(tp), 0.10 * std::sin(tp), 0.0)).norm(), 1e-12) << i;
    EXPECT_NEAR(rus->leg(i).X1.p.norm(), 0.12, 1e-12);
  }
  // Raising the platform turns every crank by the same amount (symmetry; the cranks of a pair
  // are mirror images, so their angles have opposite signs), and u = 0 at the reference.
  Vector6 up = Vector6::Zero();
  up[2] = 0.005;
  const Vector6 u = rus->actuated(up);
  EXPECT_LT(maxAbs(rus->actuated(Vector6::Zero())), 1e-12);
  EXPECT_LT((u.array().abs() - std::abs(u[0])).abs().maxCoeff(), 1e-12) << u.transpose();
  EXPECT_GT(std::abs(u[0]), 0.01);
  const double c0 = rus->inverseConditionNumber(Vector6::Zero());
  EXPECT_GT(c0, 0.01);
  std::printf("[ 6-RUS ] crank angle for +5 mm: %.5f rad; inverse condition number of A at q = 0: %.4f\n", u[0], c0);
}

TEST(Rus6Module, AgreesWithTheNumericalTwin) {
  const auto rus = makeRus(moduleOf("stewart_6rus.yml"));
  const NumericalModule numerical(moduleOf("stewart_6rus_numerical.yml"), "stewart_6rus_numerical.yml");
  EXPECT_EQ(numerical.constraintRows(), 18);
  std::mt19937 rng(7);
  const test::TwinErrors e = test::compareWithNumericalTwin(*rus, numerical, samplePose, 100, rng);
  EXPECT_LT(e.residual, 1e-12);
  EXPECT_LT(e.q, 1e-10);
  EXPECT_LT(e.G, 1e-10);
  EXPECT_LT(e.g, 1e-10);
  std::printf("[ 6-RUS ] vs NUMERICAL (100 poses): max |dq| = %.2e, |dG| = %.2e, |dg| = %.2e\n", e.q, e.G, e.g);
}

TEST(Rus6Module, DerivativesMatchFiniteDifferences) {
  const auto rus = makeRus(moduleOf("stewart_6rus.yml"));
  std::mt19937 rng(11);
  const test::DerivativeErrors e = test::compareWithFiniteDifferences(*rus, samplePose, 30, rng);
  EXPECT_LT(e.G, 1e-9);
  EXPECT_LT(e.g, 1e-8);
  std::printf("[ 6-RUS ] vs finite differences: max |dG| = %.2e, |dg| = %.2e\n", e.G, e.g);
}

TEST(Rus6Module, ForwardMapRoundTrip) {
  const auto rus = makeRus(moduleOf("stewart_6rus.yml"));
  std::mt19937 rng(17);
  const test::RoundTripErrors e = test::forwardMapRoundTrips(
      *rus, actuatorMaps(*rus), samplePose,
      [](const VectorX& y, std::mt19937& r) { return VectorX(y + 0.2 * randomPose(r)); }, 100, rng);
  EXPECT_LT(e.jacobian, 1e-12);
  EXPECT_LT(e.y, 1e-10);
  EXPECT_LT(e.u, 1e-12);
  std::printf("[ 6-RUS ] u -> y -> u: max |dy| = %.2e, |du| = %.2e rad\n", e.y, e.u);
}

TEST(Rus6Module, OutOfWorkspaceThrowsAndKeepsTheState) {
  const ModuleSpec spec = moduleOf("stewart_6rus.yml");
  const auto rus = makeRus(spec);
  ModuleState s = rus->createState();
  Vector6 y0;
  y0 << 0.01, -0.005, 0.01, 0.05, -0.03, 0.1;
  rus->closure(y0, Vector6::Constant(0.3), s);
  const VectorX y = s.y, q = s.q;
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
  // 30 cm up: the legs (6 cm cranks, ~21 cm rods) cannot reach.
  Vector6 far = Vector6::Zero();
  far[2] = 0.3;
  expectNumericalError([&] { rus->closure(far, Vector6::Zero(), s); }, "cannot reach");
  expectNumericalError([&] { rus->actuated(far); }, "leg 1 ('leg1_crank')");
  // Lower the platform until the cranks (without the limit checks) turn past their ±1 rad
  // limits while the legs still reach: that pose is outside the workspace.
  Rus6Options free;
  free.enforce_leg_limits = false;
  const Rus6Module loose(spec, "test.yml", free);
  Vector6 low = Vector6::Zero();
  while (loose.actuated(low).cwiseAbs().maxCoeff() <= 1.0 && low[2] > -0.2) low[2] -= 0.005;
  ASSERT_GT(loose.actuated(low).cwiseAbs().maxCoeff(), 1.0);
  expectNumericalError([&] { rus->closure(low, Vector6::Zero(), s); }, "crank angle would leave its joint limits");
  expectNumericalError([&] { rus->closure(Vector6::Constant(std::nan("")), Vector6::Zero(), s); }, "not finite");
  expectNumericalError([&] { rus->independentFromActuated(Vector6::Constant(1.5), s); }, "actuator values");
  Vector6 y1;
  y1 << -0.01, 0.015, -0.01, -0.1, 0.05, 0.0;
  rus->independentFromActuated(rus->actuated(y1), s);
  EXPECT_LT(maxAbs(s.y - y1), 1e-10);
}

TEST(Rus6Module, RejectsTreesThatAreNotA6Rus) {
  const ModuleSpec good = moduleOf("stewart_6rus.yml");
  const auto expectModelError = [&](const ModuleSpec& spec, const std::string& reason) {
    try {
      makeRus(spec);
      ADD_FAILURE() << "expected ModelError containing '" << reason << "'";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  };
  ModuleSpec s = good;
  s.active[2] = "leg3_u1";
  expectModelError(s, "is not the crank of a leg");
  s = good;
  s.spanning_tree.pop_back();
  expectModelError(s, "24 spanning-tree joints");
  // The 6-UPS model is not a 6-RUS (its legs end in a prismatic joint).
  ModuleSpec ups = loadSubmechanismFile(test::modelPath("spindle/stewart/stewart_6ups.yml")).modules.at(0);
  ups.type = "6-RUS";
  ups.active = {"leg1_u1", "leg2_u1", "leg3_u1", "leg4_u1", "leg5_u1", "leg6_u1"};
  expectModelError(ups, "must be a revolute ending the leg");
  // U revolutes with separate origins: the topology fits, the closed form does not; the registry
  // closes it numerically (spherical cuts at the rod-end links) with a note.
  std::ifstream in(modelFile("stewart_6rus.urdf"));
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  const std::string key = "<joint name=\"leg4_u2\" type=\"revolute\">\n    <origin xyz=\"0.0 0.0 0.0\"";
  const std::size_t at = urdf.find(key);
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, key.size(), "<joint name=\"leg4_u2\" type=\"revolute\">\n    <origin xyz=\"0.003 0.0 0.0\"");
  s = good;
  s.file_path = test::writeTempFile("spindle_stewart_rus_u_offset.urdf", urdf);
  const SubmechanismPtr m = createSubmechanism(s, "test.yml");
  EXPECT_EQ(m->typeName(), "NUMERICAL");
  ASSERT_EQ(m->notes().size(), 1u);
  EXPECT_NE(m->notes()[0].find("do not share their origin"), std::string::npos) << m->notes()[0];
  ModuleState st = m->createState();
  m->closure(VectorX::Constant(6, 0.01), VectorX::Zero(6), st);
  EXPECT_LT(maxAbs(dynamic_cast<const NumericalModule&>(*m).residual(st.q)), 1e-10);
}

TEST(Rus6Hybrid, LoadsAndRoundTripsTheDynamics) {
  const HybridModel hm = loadHybridModel(modelFile("stewart_6rus.urdf"), modelFile("stewart_6rus.yml"));
  const HybridModel hn = loadHybridModel(modelFile("stewart_6rus.urdf"), modelFile("stewart_6rus_numerical.yml"));
  EXPECT_EQ(hm.n(), 24);
  EXPECT_EQ(hm.m, 6);
  EXPECT_EQ(hm.p, 6);
  EXPECT_EQ(hm.loops, 6);
  EXPECT_TRUE(hm.warnings.empty()) << hm.warnings.front();
  HybridData hd(hm), nd(hn);
  std::mt19937 rng(31);
  double e_rt = 0.0, e_tau = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const VectorX y = randomPose(rng), yd = test::randomVector(6, rng), ydd = test::randomVector(6, rng);
    inverseDynamics(hm, hd, y, yd, ydd);
    const VectorX tau_u = hd.tau_u;
    inverseDynamics(hn, nd, y, yd, ydd);
    e_tau = std::max(e_tau, test::relErr(nd.tau_u, tau_u));
    forwardDynamics(hm, hd, y, yd, tau_u);
    e_rt = std::max(e_rt, test::relErr(hd.ydd, ydd));
  }
  EXPECT_LT(e_rt, 1e-9);
  EXPECT_LT(e_tau, 1e-9);
  std::printf("[ 6-RUS ] hybrid: inverse then forward dynamics rel. |dydd| = %.2e; tau_u vs NUMERICAL %.2e\n", e_rt,
              e_tau);
}

}  // namespace

// Every assembly mode in the workspace (polynomial continuation between the crank ends and the
// platform points), checked against the IK, the rod lengths with the crank ends rotated here, and
// multi-start Newton (the module's own forward map from random warm starts).
TEST(Rus6Module, AssemblyModesByContinuation) {
  const auto rus = makeRus(moduleOf("stewart_6rus.yml"));
  std::mt19937 rng(23);
  const Vector6 y0 = randomPose(rng);
  const Vector6 u = rus->actuated(y0);
  const std::vector<VectorX> modes = rus->assemblyModes(u);
  ASSERT_FALSE(modes.empty());
  EXPECT_LT((modes[0] - y0).cwiseAbs().maxCoeff(), 1e-9);
  double e_u = 0.0;
  double e_len = 0.0;
  for (std::size_t a = 0; a < modes.size(); ++a) {
    const Vector6 y = modes[a];
    e_u = std::max(e_u, (rus->actuated(y) - u).cwiseAbs().maxCoeff());
    const SE3 T = rus->platformPose(y);
    for (int i = 0; i < 6; ++i) {
      const Rus6Module::Leg& leg = rus->leg(i);
      const Vector3 c = leg.a + leg.R0 * (Eigen::AngleAxisd(u[i], leg.a0) * leg.X1.p);
      e_len = std::max(e_len, std::abs((T.act(leg.p) - c).norm() - leg.o.norm()));
    }
    for (std::size_t b = 0; b < a; ++b) EXPECT_GT((modes[b] - modes[a]).cwiseAbs().maxCoeff(), 1e-6);
  }
  EXPECT_LT(e_u, 1e-10);
  EXPECT_LT(e_len, 1e-12);
  ModuleState s = rus->createState();
  int converged = 0;
  int missed = 0;
  for (int it = 0; it < 300; ++it) {
    s.y = 4.0 * randomPose(rng);
    try {
      rus->independentFromActuated(u, s);
    } catch (const NumericalError&) {
      continue;
    }
    ++converged;
    const SE3 Ts = rus->platformPose(s.y);
    const bool known = std::any_of(modes.begin(), modes.end(), [&](const VectorX& y) {
      const SE3 T = rus->platformPose(y);
      return (T.R - Ts.R).cwiseAbs().maxCoeff() < 1e-8 && (T.p - Ts.p).cwiseAbs().maxCoeff() < 1e-9;
    });
    if (!known) ++missed;
  }
  EXPECT_EQ(missed, 0);
  std::printf(
      "[ 6-RUS ] %zu assembly modes in the workspace; IK - u %.1e rad, rod lengths %.1e m; multi-start "
      "Newton: %d converged, %d not found\n",
      modes.size(), e_u, e_len, converged, missed);
}
