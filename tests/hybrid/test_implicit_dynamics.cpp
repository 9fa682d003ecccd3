// Forward dynamics with implicit loop constraints (eq. 7.30) against the direct method (eq. 7.36)
// on every hybrid test model and the full RH5: the two share only the spanning tree, so agreement
// checks the explicit closures G, g against the cut-joint constraints. Also: a planar four-bar
// closed with a 6-row weld (rank(K) = 3 < 6 rows), Baumgarte stabilisation in a simulation that
// starts off the constraint manifold, the method dispatch, and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "hybrid_models.hpp"
#include "module_chains.hpp"
#include "spindle/error.hpp"
#include "spindle/hybrid/forward_dynamics.hpp"
#include "spindle/hybrid/implicit_dynamics.hpp"
#include "test_models.hpp"

using namespace spindle;
using namespace spindle::test;

namespace {

const HybridModel& fullRh5() {
  static const HybridModel hm = loadHybridModel(modelPath("arc-opt-wbc/models/rh5/urdf/rh5_hybrid.urdf"),
                                                modelPath("arc-opt-wbc/models/rh5/hyrodyn/rh5_hybrid.yml"));
  return hm;
}

struct Case {
  std::string name;
  const HybridModel* model;
  double scale;
};

std::vector<Case> allModels() {
  std::vector<Case> out;
  for (const NamedHybrid& h : hybridModels()) out.push_back({h.name, &h.model, h.scale});
  out.push_back({"rh5_full", &fullRh5(), 0.3});
  return out;
}

ExternalForces randomWrenches(const HybridModel& hm, std::mt19937& rng) {
  ExternalForces f(hm.tree.nbodies, Force::Zero());
  for (int i = 1; i < hm.tree.nbodies; i += 3) f[i] = Force(5.0 * randomVector(6, rng));
  return f;
}

// A planar four-bar in the x–z plane (revolute axes along y, gravity in the plane): crank O–A,
// coupler A–B, rocker B–D, and a fourth revolute at D to a link L4 that the cut welds to the
// base. Cutting a link instead of a joint gives a 6-row weld of which only 3 rows are independent
// (the loop is planar): rank(K) = 3 < n_c = 6, n = 4, m = 1.
const char* kFourBarUrdf = R"(<?xml version="1.0"?>
<robot name="four_bar">
  <link name="base"/>
  <link name="L1"><inertial><origin xyz="0 0 0.05"/><mass value="1.0"/>
    <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.001"/></inertial></link>
  <link name="L2"><inertial><origin xyz="0.15 0 0.025"/><mass value="2.0"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <link name="L3"><inertial><origin xyz="0 0 -0.075"/><mass value="1.5"/>
    <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.001"/></inertial></link>
  <link name="L4"><inertial><origin xyz="0.02 0 0"/><mass value="0.3"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="J1" type="revolute"><parent link="base"/><child link="L1"/>
    <origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="100" velocity="10"/></joint>
  <joint name="J2" type="revolute"><parent link="L1"/><child link="L2"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="100" velocity="10"/></joint>
  <joint name="J3" type="revolute"><parent link="L2"/><child link="L3"/>
    <origin xyz="0.3 0 0.05"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="100" velocity="10"/></joint>
  <joint name="J4" type="revolute"><parent link="L3"/><child link="L4"/>
    <origin xyz="0 0 -0.15"/><axis xyz="0 1 0"/><limit lower="-3.2" upper="3.2" effort="100" velocity="10"/></joint>
</robot>
)";

const char* kFourBarYml = R"(submechanisms:
- name: four_bar
  type: NUMERICAL
  jointnames_independent: [J1]
  jointnames_spanningtree: [J1, J2, J3, J4]
  jointnames_active: [J1]
  loop_constraints:
  - cut_joint: ground_weld
    predecessor_body: base
    successor_body: L4
    constraint_axes:
    - {name: RX, axis: [1, 0, 0, 0, 0, 0]}
    - {name: RY, axis: [0, 1, 0, 0, 0, 0]}
    - {name: RZ, axis: [0, 0, 1, 0, 0, 0]}
    - {name: TX, axis: [0, 0, 0, 1, 0, 0]}
    - {name: TY, axis: [0, 0, 0, 0, 1, 0]}
    - {name: TZ, axis: [0, 0, 0, 0, 0, 1]}
)";

const HybridModel& fourBar() {
  static const HybridModel hm = loadHybridModel(writeTempFile("spindle_implicit_four_bar.urdf", kFourBarUrdf),
                                                writeTempFile("spindle_implicit_four_bar.yml", kFourBarYml));
  return hm;
}

// max relative error of implicit against direct over random states, torques and wrenches.
double compareWithDirect(const HybridModel& hm, double scale, int trials, unsigned seed) {
  std::mt19937 rng(seed);
  HybridData dd(hm), di(hm);
  double worst = 0.0;
  for (int t = 0; t < trials; ++t) {
    const VectorX y = randomY(hm, rng, scale);
    const VectorX yd = 0.5 * randomVector(hm.m, rng);
    const VectorX tau_u = 10.0 * randomVector(hm.p, rng), tau_y = 10.0 * randomVector(hm.m, rng);
    const ExternalForces f = randomWrenches(hm, rng);
    const ExternalForces* f_ext = t % 2 ? &f : nullptr;
    forwardDynamics(hm, dd, y, yd, tau_u, f_ext);
    forwardDynamicsImplicit(hm, di, y, yd, tau_u, f_ext);
    EXPECT_TRUE(di.qdd.allFinite());
    worst = std::max({worst, relErr(di.ydd, dd.ydd), relErr(di.qdd, dd.qdd), relErr(di.udd, dd.udd)});
    forwardDynamicsIndependent(hm, dd, y, yd, tau_y, f_ext);
    forwardDynamicsImplicitIndependent(hm, di, y, yd, tau_y, f_ext);
    worst = std::max({worst, relErr(di.ydd, dd.ydd), relErr(di.qdd, dd.qdd)});
  }
  return worst;
}

}  // namespace

TEST(ImplicitDynamics, MatchesDirectOnEveryModel) {
  for (const Case& c : allModels()) {
    const double err = compareWithDirect(*c.model, c.scale, c.name == "rh5_full" ? 6 : 15, 17);
    std::cout << "[implicit vs direct] " << c.name << ": max relative error " << err << "\n";
    EXPECT_LT(err, 1e-9) << c.name;
  }
}

TEST(ImplicitDynamics, TreeStateFormOnTheManifoldIsTheSame) {
  const HybridModel& hm = hybridModels().front().model;
  std::mt19937 rng(3);
  HybridData d(hm), dt(hm);
  const VectorX y = randomY(hm, rng), yd = randomVector(hm.m, rng), tau_u = randomVector(hm.p, rng);
  forwardDynamicsImplicit(hm, d, y, yd, tau_u);
  const VectorX q = d.q, qd = d.qd, tau = d.tau;
  forwardDynamicsImplicitTree(hm, dt, q, qd, tau);
  EXPECT_LT(relErr(dt.qdd, d.qdd), 1e-12);
  EXPECT_LT(relErr(dt.ydd, d.ydd), 1e-12);
  EXPECT_LT(relErr(dt.y, y), 1e-12);
  EXPECT_LT(loopConstraints(hm, dt, q, qd).phi.cwiseAbs().maxCoeff(), 1e-10);
}

TEST(ImplicitDynamics, RedundantPlanarConstraints) {
  const HybridModel& hm = fourBar();
  ASSERT_EQ(hm.n(), 4);
  ASSERT_EQ(hm.m, 1);
  HybridData d(hm);
  const ImplicitWorkspace& ws = implicitWorkspace(hm, d);
  ASSERT_EQ(ws.rows, 6);
  std::mt19937 rng(5);
  const VectorX y = randomY(hm, rng);
  const VectorX yd = VectorX::Constant(1, 0.7);
  loopConstraints(
      hm, d,
      [&] {
        systemState(hm, d, y, yd, VectorX::Zero(1));
        return d.q;
      }(),
      d.qd);
  Eigen::ColPivHouseholderQR<MatrixX> qr(ws.K);
  qr.setThreshold(1e-9);
  EXPECT_EQ(qr.rank(), 3);  // rank(K) < n_c: the KKT matrix of eq. 7.30 is singular
  const double err = compareWithDirect(hm, 1.0, 30, 23);
  std::cout << "[implicit vs direct] four_bar (6-row weld, rank 3): max relative error " << err << "\n";
  EXPECT_LT(err, 1e-9);
}

namespace {

// RK4 with the implicit dynamics from q0 at rest under gravity (accurate enough that the
// integrator's own drift is far below the decay measured); returns max |φ| at the end.
double simulate(const HybridModel& hm, VectorX q, double alpha, double t_end, double dt) {
  HybridData d(hm);
  implicitWorkspace(hm, d).alpha.setConstant(alpha);
  VectorX qd = VectorX::Zero(hm.n());
  const VectorX tau = VectorX::Zero(hm.n());
  auto accel = [&](const VectorX& x, const VectorX& v) {
    forwardDynamicsImplicitTree(hm, d, x, v, tau);
    return VectorX(d.qdd);
  };
  for (double t = 0.0; t < t_end - 0.5 * dt; t += dt) {
    const VectorX a1 = accel(q, qd);
    const VectorX v2 = qd + 0.5 * dt * a1, a2 = accel(q + 0.5 * dt * qd, v2);
    const VectorX v3 = qd + 0.5 * dt * a2, a3 = accel(q + 0.5 * dt * v2, v3);
    const VectorX v4 = qd + dt * a3, a4 = accel(q + dt * v3, v4);
    q += dt / 6.0 * (qd + 2.0 * v2 + 2.0 * v3 + v4);
    qd += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  }
  return loopConstraints(hm, d, q, qd).phi.cwiseAbs().maxCoeff();
}

}  // namespace

TEST(ImplicitDynamics, BaumgarteStabilisationPullsDriftBack) {
  const HybridModel& hm = fourBar();
  HybridData d(hm);
  VectorX y(1);
  y << 0.3;
  systemState(hm, d, y, VectorX::Zero(1), VectorX::Zero(1));
  VectorX q0 = d.q;
  q0[2] += 2e-3;  // off the manifold: the rocker turned by 2 mrad
  const double phi0 = loopConstraints(hm, d, q0, VectorX::Zero(4)).phi.cwiseAbs().maxCoeff();
  ASSERT_GT(phi0, 1e-4);
  // Critically damped with α = 20/s: the error falls as (1 + αt) e^{−αt}, 2e-8 after 1 s.
  const double stabilised = simulate(hm, q0, 20.0, 1.0, 1e-3);
  const double free_drift = simulate(hm, q0, 0.0, 1.0, 1e-3);
  std::cout << "[baumgarte] |phi| " << phi0 << " -> " << stabilised << " (alpha 20/s, 1 s), " << free_drift
            << " (alpha 0)\n";
  // Measured: 2e-3 -> 2.7e-10 (the linear theory gives 21 e^-20 = 4e-8 relative), and α = 0 keeps
  // the initial error (φ̇ = 0 at rest and φ̈ = 0 enforced).
  EXPECT_LT(stabilised, 1e-6 * phi0);
  EXPECT_GT(free_drift, 0.9 * phi0);
}

TEST(ImplicitDynamics, SingularConfigurationNamesTheModule) {
  const HybridModel& hm = fourBar();
  HybridData d(hm);
  // All four pivots on one line (the crank along x, coupler and rocker folded onto it): the
  // in-plane rows of K lose rank.
  VectorX q(4);
  const double phi = std::atan(1.0 / 6.0);
  q << M_PI / 2, phi - M_PI / 2, M_PI / 2 - phi, 0.0;
  try {
    forwardDynamicsImplicitTree(hm, d, q, VectorX::Zero(4), VectorX::Zero(4));
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("four_bar"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rank 2"), std::string::npos) << e.what();
  }
}

TEST(ImplicitDynamics, SizesAreChecked) {
  const HybridModel& hm = fourBar();
  HybridData d(hm);
  EXPECT_THROW(forwardDynamicsImplicit(hm, d, VectorX::Zero(1), VectorX::Zero(1), VectorX::Zero(2)), Error);
  EXPECT_THROW(forwardDynamicsImplicitTree(hm, d, VectorX::Zero(3), VectorX::Zero(4), VectorX::Zero(4)), Error);
}

TEST(ForwardDynamicsMethods, NamesRoundTrip) {
  for (const std::string& name : forwardDynamicsMethodNames())
    EXPECT_EQ(forwardDynamicsMethodName(parseForwardDynamicsMethod(name)), name);
  try {
    parseForwardDynamicsMethod("aba");
    FAIL() << "expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'aba'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("auto, direct, embedding, implicit"), std::string::npos) << e.what();
  }
  EXPECT_EQ(automaticForwardDynamicsMethod(fourBar()), ForwardDynamicsMethod::Direct);
  EXPECT_EQ(automaticForwardDynamicsMethod(fullRh5()), ForwardDynamicsMethod::Direct);  // m = 38
  const HybridModel chain = loadGenerated(lambdaChain(kEmbeddingFromDof), "automatic_chain");
  EXPECT_EQ(automaticForwardDynamicsMethod(chain), ForwardDynamicsMethod::Embedding);
}

// The three methods through the dispatch, and Automatic, on every model.
TEST(ForwardDynamicsMethods, DirectImplicitEmbeddingAgree) {
  std::vector<Case> cases = allModels();
  cases.push_back({"four_bar", &fourBar(), 1.0});
  for (const Case& c : cases) {
    const HybridModel& hm = *c.model;
    std::mt19937 rng(29);
    HybridData d(hm);
    for (int t = 0; t < 4; ++t) {
      const VectorX y = randomY(hm, rng, c.scale), yd = 0.5 * randomVector(hm.m, rng);
      const VectorX tau_u = 10.0 * randomVector(hm.p, rng);
      const ExternalForces f = randomWrenches(hm, rng);
      forwardDynamics(hm, d, y, yd, tau_u, ForwardDynamicsMethod::Direct, &f);
      const VectorX ydd = d.ydd, qdd = d.qdd;
      for (ForwardDynamicsMethod m :
           {ForwardDynamicsMethod::Implicit, ForwardDynamicsMethod::Embedding, ForwardDynamicsMethod::Automatic}) {
        forwardDynamics(hm, d, y, yd, tau_u, m, &f);
        EXPECT_LT(relErr(d.ydd, ydd), 1e-9) << c.name << " " << forwardDynamicsMethodName(m);
        EXPECT_LT(relErr(d.qdd, qdd), 1e-9) << c.name << " " << forwardDynamicsMethodName(m);
      }
    }
  }
}
