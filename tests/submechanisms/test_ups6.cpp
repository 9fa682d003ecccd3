// The analytical 6-UPS Stewart–Gough platform (models/spindle/stewart): agreement with the
// NUMERICAL twin of the same URDF (spherical cut joints at the rod ends), finite differences, the
// forward map, workspace errors, a prismatic line that misses the U centre, topology errors, and
// the whole model through HybridModel (inverse then forward dynamics).
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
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
#include "spindle/submechanisms/ups6.hpp"
#include "test_models.hpp"
#include "twin_checks.hpp"

using namespace spindle;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

double maxAbs(const MatrixX& a) { return a.cwiseAbs().maxCoeff(); }

std::string modelFile(const std::string& name) { return test::modelPath("spindle/stewart/" + name); }

ModuleSpec moduleOf(const std::string& yml) { return loadSubmechanismFile(modelFile(yml)).modules.at(0); }

std::shared_ptr<const Ups6Module> makeUps(const ModuleSpec& spec) {
  const SubmechanismPtr m = createSubmechanism(spec, "test.yml");
  auto a = std::dynamic_pointer_cast<const Ups6Module>(m);
  if (!a) {
    std::string why = m->typeName();
    for (const std::string& n : m->notes()) why += "; " + n;
    throw std::runtime_error("the registry did not build a Ups6Module: " + why);
  }
  return a;
}

// A pose within ±2 cm and ±10° of the reference (y = x, y, z, roll, pitch, yaw).
Vector6 randomPose(std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector6 y;
  for (int i = 0; i < 3; ++i) y[i] = scale * 0.02 * u(rng);
  for (int i = 3; i < 6; ++i) y[i] = scale * 10.0 * kDeg * u(rng);
  return y;
}

VectorX samplePose(std::mt19937& rng) { return randomPose(rng); }

test::ActuatorMaps actuatorMaps(const Ups6Module& m) {
  return {[&m](const VectorX& y) { return VectorX(m.actuated(y)); },
          [&m](const VectorX& y) { return MatrixX(m.actuatorJacobian(y)); }};
}

TEST(Ups6Module, JointTableAndGeometry) {
  const auto ups = makeUps(moduleOf("stewart_6ups.yml"));
  EXPECT_EQ(ups->typeName(), "6-UPS");
  EXPECT_EQ(ups->n(), 24);
  EXPECT_EQ(ups->nq(), 24);
  EXPECT_EQ(ups->m(), 6);
  EXPECT_EQ(ups->p(), 6);
  EXPECT_EQ(ups->loops(), 6);
  EXPECT_TRUE(ups->notes().empty());
  EXPECT_EQ(ups->baseLink(), "base");
  EXPECT_EQ(ups->platformLink(), "platform");
  const ModuleState s = ups->createState();
  EXPECT_LT(maxAbs(s.q), 1e-12);
  // The README's dimensions: base points on a 0.15 m circle at 120° k ± 10°, platform points on a
  // 0.10 m circle at 120° k ± 50°, platform 0.25 m above the base.
  for (int i = 0; i < 6; ++i) {
    const double k = i / 2, sgn = i % 2 == 0 ? -1.0 : 1.0;
    const double tb = (120.0 * k + 10.0 * sgn) * kDeg, tp = (120.0 * k + 50.0 * sgn) * kDeg;
    EXPECT_LT((ups->leg(i).b - Vector3(0.15 * std::cos(tb), 0.15 * std::sin(tb), 0.0)).norm(), 1e-12) << i;
    EXPECT_LT((ups->leg(i).p - Vector3(0.10 * std::cos(tp), 0.10 * std::sin(tp), 0.0)).norm(), 1e-12) << i;
  }
  EXPECT_LT((ups->platformPose(Vector6::Zero()).p - Vector3(0, 0, 0.25)).norm(), 1e-15);
  // All six rods are equally long at the symmetric reference: √(0.25² + |b − p|²).
  const Vector6 d = ups->rodLengths(Vector6::Zero());
  const double horizontal = std::sqrt(0.15 * 0.15 + 0.1 * 0.1 - 2 * 0.15 * 0.1 * std::cos(40.0 * kDeg));
  EXPECT_LT((d.array() - std::hypot(0.25, horizontal)).abs().maxCoeff(), 1e-12) << d.transpose();
  // σ_min/σ_max of A = ∂u/∂y against the NUMERICAL twin's G_u (A mixes m/m and m/rad columns,
  // so the number depends on the units: here about 0.04, the rotations being ~0.1 m levers).
  const double c0 = ups->inverseConditionNumber(Vector6::Zero());
  const NumericalModule numerical(moduleOf("stewart_6ups_numerical.yml"), "stewart_6ups_numerical.yml");
  ModuleState sn = numerical.createState();
  numerical.closure(VectorX::Zero(6), VectorX::Zero(6), sn);
  const MatrixX Gu = sn.Gu;
  const Eigen::JacobiSVD<MatrixX> svd(Gu);
  EXPECT_NEAR(c0, svd.singularValues()[5] / svd.singularValues()[0], 1e-12);
  EXPECT_GT(c0, 0.01);
  EXPECT_LE(c0, 1.0);
  // A pure vertical motion lengthens all rods alike.
  Vector6 up = Vector6::Zero();
  up[2] = 0.01;
  const Vector6 u_up = ups->actuated(up);
  EXPECT_LT((u_up.array() - (std::hypot(0.26, horizontal) - std::hypot(0.25, horizontal))).abs().maxCoeff(), 1e-14);
  std::printf("[ 6-UPS ] rod length at q = 0: %.6f m, inverse condition number of A: %.4f\n", d[0], c0);
}

TEST(Ups6Module, AgreesWithTheNumericalTwin) {
  const auto ups = makeUps(moduleOf("stewart_6ups.yml"));
  const NumericalModule numerical(moduleOf("stewart_6ups_numerical.yml"), "stewart_6ups_numerical.yml");
  EXPECT_EQ(numerical.constraintRows(), 18);
  EXPECT_TRUE(numerical.notes().empty());
  std::mt19937 rng(7);
  const test::TwinErrors e = test::compareWithNumericalTwin(*ups, numerical, samplePose, 100, rng);
  EXPECT_EQ(e.Gu, 0.0);
  EXPECT_LT(e.residual, 1e-12);
  EXPECT_LT(e.q, 1e-10);
  EXPECT_LT(e.G, 1e-10);
  EXPECT_LT(e.g, 1e-10);
  std::printf("[ 6-UPS ] vs NUMERICAL (100 poses): max |dq| = %.2e, |dG| = %.2e, |dg| = %.2e\n", e.q, e.G, e.g);
}

TEST(Ups6Module, DerivativesMatchFiniteDifferences) {
  const auto ups = makeUps(moduleOf("stewart_6ups.yml"));
  const test::ActuatorMaps maps = actuatorMaps(*ups);
  std::mt19937 rng(11);
  const test::DerivativeErrors e = test::compareWithFiniteDifferences(*ups, samplePose, 30, rng, &maps);
  EXPECT_LT(e.G, 1e-9);
  EXPECT_LT(e.A, 1e-9);
  EXPECT_LT(e.g, 1e-8);
  std::printf("[ 6-UPS ] vs finite differences: max |dG| = %.2e, |dA| = %.2e, |dg| = %.2e\n", e.G, e.A, e.g);
}

TEST(Ups6Module, ForwardMapRoundTrip) {
  const auto ups = makeUps(moduleOf("stewart_6ups.yml"));
  std::mt19937 rng(17);
  // Start from a neighbouring pose (the previous configuration).
  const test::RoundTripErrors e = test::forwardMapRoundTrips(
      *ups, actuatorMaps(*ups), samplePose,
      [](const VectorX& y, std::mt19937& r) { return VectorX(y + 0.2 * randomPose(r)); }, 100, rng);
  EXPECT_LT(e.q_active, 1e-12);
  EXPECT_LT(e.jacobian, 1e-13);
  EXPECT_LT(e.y, 1e-10);
  EXPECT_LT(e.u, 1e-12);
  std::printf("[ 6-UPS ] u -> y -> u: max |dy| = %.2e, |du| = %.2e m\n", e.y, e.u);
}

TEST(Ups6Module, OutOfWorkspaceThrowsAndKeepsTheState) {
  const ModuleSpec spec = moduleOf("stewart_6ups.yml");
  const auto ups = makeUps(spec);
  ModuleState s = ups->createState();
  Vector6 y0;
  y0 << 0.01, -0.005, 0.01, 0.05, -0.03, 0.1;
  ups->closure(y0, Vector6::Constant(0.3), s);
  const VectorX y = s.y, q = s.q, g = s.g;
  const MatrixX G = s.G;
  const auto unchanged = [&] { return s.y == y && s.q == q && s.G == G && s.g == g; };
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
  // Strokes ±0.08 m (URDF limits) of 0.268 m rods: 10 cm up needs 9.5 cm, 10 cm down −8.9 cm.
  Vector6 high = Vector6::Zero(), low = Vector6::Zero();
  high[2] = 0.1;
  low[2] = -0.1;
  expectNumericalError([&] { ups->closure(high, Vector6::Zero(), s); }, "too long");
  expectNumericalError([&] { ups->closure(low, Vector6::Zero(), s); }, "too short");
  expectNumericalError([&] { ups->actuated(high); }, "leg 1 ('leg1_act')");
  expectNumericalError([&] { ups->closure(Vector6::Constant(std::nan("")), Vector6::Zero(), s); }, "not finite");
  expectNumericalError([&] { ups->independentFromActuated(Vector6::Constant(0.2), s); }, "actuator values");
  expectNumericalError([&] { ups->independentFromActuated(Vector6::Constant(std::nan("")), s); }, "not finite");
  // Rods of unequal length beyond what the platform can follow.
  Vector6 twisted;
  twisted << 0.08, -0.08, 0.08, -0.08, 0.08, -0.08;
  expectNumericalError([&] { ups->independentFromActuated(twisted, s); }, "actuator values");

  // Without the limit checks the geometry still fails cleanly: the platform point of leg 1 moved
  // onto its U centre (zero rod length) and a leg aligned with its first U axis (singular U).
  Ups6Options free;
  free.enforce_leg_limits = false;
  const Ups6Module loose(spec, "test.yml", free);
  ModuleState sl = loose.createState();
  Vector6 onto = Vector6::Zero();
  onto.head<3>() = loose.leg(0).b - loose.platformPose(Vector6::Zero()).act(loose.leg(0).p);
  EXPECT_THROW(loose.closure(onto, Vector6::Zero(), sl), NumericalError);
  try {
    loose.actuated(onto);
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot reach"), std::string::npos) << e.what();
  }
  // Leg 1's first U axis w1 (horizontal): put the platform point on the line b_1 + t w1.
  const Vector3 w1 = loose.leg(0).R1 * loose.leg(0).a1;
  Vector6 aligned = Vector6::Zero();
  aligned.head<3>() = loose.leg(0).b + 0.2 * w1 - loose.platformPose(Vector6::Zero()).act(loose.leg(0).p);
  try {
    loose.actuated(aligned);
    ADD_FAILURE() << "a rod along its first U axis should be singular";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("singular U joint"), std::string::npos) << e.what();
  }
  // The state is still usable.
  Vector6 y1;
  y1 << -0.01, 0.015, -0.01, -0.1, 0.05, 0.0;
  ups->independentFromActuated(ups->actuated(y1), s);
  EXPECT_LT(maxAbs(s.y - y1), 1e-10);
}

// ---------------------------------------------------------------------------------------------
// Variants of the model, written by the test: the prismatic line off the U centre (as in the RH5
// torso's rods), and trees that are not a 6-UPS.

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Moves the origin of every P joint by `offset` in its U_i2 frame (x, y): the rod's line then
// misses the U centre.
std::string offsetRods(const std::string& urdf, double offset) {
  std::string out = urdf;
  for (int i = 1; i <= 6; ++i) {
    const std::string key = "<joint name=\"leg" + std::to_string(i) + "_act\" type=\"prismatic\">\n    <origin xyz=\"";
    const std::size_t at = out.find(key);
    if (at == std::string::npos) throw std::runtime_error("no leg" + std::to_string(i) + "_act in the URDF");
    const std::size_t start = at + key.size();
    const std::size_t end = out.find('"', start);
    std::istringstream xyz(out.substr(start, end - start));
    double x = 0, y = 0, z = 0;
    xyz >> x >> y >> z;
    std::ostringstream rep;
    rep.precision(17);
    rep << x + offset << " " << y - 0.5 * offset << " " << z;
    out.replace(start, end - start, rep.str());
  }
  return out;
}

TEST(Ups6Module, RodLineOffTheUCentre) {
  // 5 mm off: the rod ends move with the P origins, so the platform points differ from the model's.
  const std::string urdf =
      test::writeTempFile("spindle_stewart_offset.urdf", offsetRods(readFile(modelFile("stewart_6ups.urdf")), 0.005));
  ModuleSpec spec = moduleOf("stewart_6ups.yml");
  spec.file_path = urdf;
  ModuleSpec twin = moduleOf("stewart_6ups_numerical.yml");
  twin.file_path = urdf;
  const auto ups = makeUps(spec);
  EXPECT_GT((ups->leg(0).o - ups->leg(0).a.dot(ups->leg(0).o) * ups->leg(0).a).norm(), 4e-3);
  const NumericalModule numerical(twin, "test.yml");
  ModuleState sa = ups->createState(), sn = numerical.createState();
  std::mt19937 rng(5);
  double e = 0.0;
  for (int it = 0; it < 50; ++it) {
    const VectorX y = randomPose(rng), yd = test::randomVector(6, rng);
    ups->closure(y, yd, sa);
    numerical.closure(y, yd, sn);
    e = std::max({e, maxAbs(sa.q - sn.q), maxAbs(sa.G - sn.G), maxAbs(sa.g - sn.g)});
    // The stroke is no longer ℓ − ℓ₀.
    const Vector6 u = ups->actuated(Vector6(y));
    ups->independentFromActuated(u, sa);
    EXPECT_LT(maxAbs(sa.y - y), 1e-10);
  }
  EXPECT_LT(e, 1e-10);
  std::printf("[ 6-UPS ] rod line 5 mm off the U centre, vs NUMERICAL: max |d(q, G, g)| = %.2e\n", e);
}

TEST(Ups6Module, RejectsTreesThatAreNotA6Ups) {
  const ModuleSpec good = moduleOf("stewart_6ups.yml");
  const auto expectModelError = [&](const ModuleSpec& spec, const std::string& reason) {
    try {
      makeUps(spec);
      ADD_FAILURE() << "expected ModelError containing '" << reason << "'";
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(good.label()), std::string::npos) << e.what();
    }
  };
  ModuleSpec s = good;
  s.active[2] = "leg3_u1";
  expectModelError(s, "is not the rod of a leg");
  s = good;
  s.independent[5] = "leg1_u1";
  expectModelError(s, "hang from outside the module");
  s = good;
  s.independent[5] = "leg1_u2";
  expectModelError(s, "one chain of six joints");
  s = good;
  s.spanning_tree.pop_back();
  expectModelError(s, "24 spanning-tree joints");
  s = good;
  s.file_path.clear();
  expectModelError(s, "needs a file_path");
  s = good;
  s.independent.pop_back();
  expectModelError(s, "six independent joints");
  // The RH5 torso is a 2-SPU+1U, not a 6-UPS.
  s = good;
  s.file_path = test::modelPath("arc-opt-wbc/models/rh5/hyrodyn/Body.urdf");
  try {
    makeUps(s);
    ADD_FAILURE() << "the RH5 torso is not a 6-UPS";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("Body.urdf"), std::string::npos) << e.what();
  }
  // U revolutes with separate origins: the topology fits, the closed form does not; the
  // registry closes it numerically with a note.
  std::string urdf = readFile(modelFile("stewart_6ups.urdf"));
  const std::string key = "<joint name=\"leg4_u2\" type=\"revolute\">\n    <origin xyz=\"0.0 0.0 0.0\"";
  const std::size_t at = urdf.find(key);
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, key.size(), "<joint name=\"leg4_u2\" type=\"revolute\">\n    <origin xyz=\"0.003 0.0 0.0\"");
  s = good;
  s.file_path = test::writeTempFile("spindle_stewart_u_offset.urdf", urdf);
  const SubmechanismPtr m = createSubmechanism(s, "test.yml");
  EXPECT_EQ(m->typeName(), "NUMERICAL");
  ASSERT_EQ(m->notes().size(), 1u);
  EXPECT_NE(m->notes()[0].find("do not share their origin"), std::string::npos) << m->notes()[0];
  EXPECT_EQ(m->n(), 24);
  EXPECT_EQ(m->m(), 6);
  EXPECT_EQ(m->p(), 6);
}

// ---------------------------------------------------------------------------------------------
// The whole robot: the platform as the only module of a hybrid model.

TEST(Ups6Hybrid, LoadsAndRoundTripsTheDynamics) {
  const HybridModel hm = loadHybridModel(modelFile("stewart_6ups.urdf"), modelFile("stewart_6ups.yml"));
  const HybridModel hn = loadHybridModel(modelFile("stewart_6ups.urdf"), modelFile("stewart_6ups_numerical.yml"));
  ASSERT_EQ(hm.moduleCount(), 1);
  EXPECT_EQ(hm.modules[0]->typeName(), "6-UPS");
  EXPECT_EQ(hn.modules[0]->typeName(), "NUMERICAL");
  // n = 6 platform joints + 6 legs × (U1, U2, P) = 24; m = 6; p = 6; six loops.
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
  std::printf("[ 6-UPS ] hybrid: inverse then forward dynamics rel. |dydd| = %.2e; tau_u vs NUMERICAL %.2e\n", e_rt,
              e_tau);
}

}  // namespace

namespace {

bool containsPose(const std::vector<SE3>& set, const SE3& T, double tol) {
  return std::any_of(set.begin(), set.end(), [&](const SE3& o) {
    return (o.R - T.R).cwiseAbs().maxCoeff() < tol && (o.p - T.p).cwiseAbs().maxCoeff() < tol;
  });
}

}  // namespace

// Every assembly mode by polynomial continuation, checked against multi-start Newton (the module's
// own forward map from random warm starts), the IK, and the mirror symmetry of the planar base and
// platform (both joint circles in their frames' z = 0 planes).
TEST(Ups6Module, AssemblyModesByContinuation) {
  const auto m = makeUps(moduleOf("stewart_6ups.yml"));
  std::mt19937 rng(17);
  const Vector6 y0 = randomPose(rng);
  const Vector6 u = m->actuated(y0);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<SE3> poses = m->platformPoses(u);
  const double s_poses = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<VectorX> modes = m->assemblyModes(u);
  ASSERT_FALSE(modes.empty());
  // The physical pose is found, first.
  EXPECT_LT(maxAbs(modes[0] - y0), 1e-9);
  EXPECT_TRUE(containsPose(poses, m->platformPose(y0), 1e-9));
  double e_u = 0.0;
  double e_len = 0.0;
  for (std::size_t a = 0; a < modes.size(); ++a) {
    const Vector6 y = modes[a];
    e_u = std::max(e_u, maxAbs(m->actuated(y) - u));
    EXPECT_TRUE(containsPose(poses, m->platformPose(y), 1e-9));
    for (std::size_t b = 0; b < a; ++b) EXPECT_GT(maxAbs(modes[b] - modes[a]), 1e-6);
  }
  for (const SE3& T : poses) {
    for (int i = 0; i < 6; ++i) {
      const Ups6Module::Leg& leg = m->leg(i);
      e_len = std::max(e_len, std::abs((T.act(leg.p) - leg.b).norm() - (leg.o + u[i] * leg.a).norm()));
    }
    EXPECT_LT(maxAbs(T.R.transpose() * T.R - Matrix3::Identity()), 1e-12);
    EXPECT_GT(T.R.determinant(), 0.0);
  }
  EXPECT_LT(e_u, 1e-10);
  EXPECT_LT(e_len, 1e-12);
  // Mirror pairs through the base plane z = 0: R' = M R M, p' = M p.
  const Matrix3 M = Vector3(1, 1, -1).asDiagonal();
  for (int i = 0; i < 6; ++i) {
    ASSERT_LT(std::abs(m->leg(i).b.z()), 1e-12);
    ASSERT_LT(std::abs(m->leg(i).p.z()), 1e-12);
  }
  int below = 0;
  for (const SE3& T : poses) {
    EXPECT_TRUE(containsPose(poses, SE3(M * T.R * M, M * T.p), 1e-9));
    below += T.p.z() < 0.0 ? 1 : 0;
  }
  EXPECT_EQ(2 * below, static_cast<int>(poses.size()));
  // Independent: the forward map (damped Newton on the IK) from random warm starts.
  ModuleState s = m->createState();
  int converged = 0;
  int missed = 0;
  for (int it = 0; it < 300; ++it) {
    s.y = randomPose(rng, 6.0);
    try {
      m->independentFromActuated(u, s);
    } catch (const NumericalError&) {
      continue;
    }
    ++converged;
    const bool known = std::any_of(modes.begin(), modes.end(), [&](const VectorX& y) {
      return maxAbs(m->platformPose(y).R - m->platformPose(s.y).R) < 1e-8 &&
             maxAbs(m->platformPose(y).p - m->platformPose(s.y).p) < 1e-9;
    });
    if (!known) ++missed;
  }
  EXPECT_EQ(missed, 0);
  std::printf(
      "[ 6-UPS ] %zu real assemblies (%d below the base), %zu in the workspace; continuation %.1f s; "
      "IK - u %.1e m, leg lengths %.1e m; multi-start Newton: %d converged, %d not found\n",
      poses.size(), below, modes.size(), s_poses, e_u, e_len, converged, missed);
}
