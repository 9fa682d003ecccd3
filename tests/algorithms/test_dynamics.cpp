// Dynamics cross-checked by independent routes, on every tree model:
// CRBA + nonlinear effects = RNEA, the one-pass mass matrix and world-frame RNEA = CRBA and RNEA, CRBA columns = RNEA
// with unit accelerations, ABA = CRBA solve, external wrenches = Jacobian transpose, and energy balance along a
// simulated motion.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "spindle/algorithms/aba.hpp"
#include "spindle/algorithms/crba.hpp"
#include "spindle/algorithms/energy.hpp"
#include "spindle/algorithms/jacobian.hpp"
#include "spindle/algorithms/mass_matrix_and_rnea.hpp"
#include "spindle/algorithms/rnea.hpp"
#include "test_models.hpp"

using namespace spindle;
using namespace spindle::test;

namespace {

constexpr double kTol = 1e-9;

class TreeDynamics : public ::testing::TestWithParam<int> {
 protected:
  const NamedModel& nm() const { return treeModels()[GetParam()]; }
};

ExternalForces randomWrenches(const Model& m, std::mt19937& rng) {
  ExternalForces f(m.nbodies);
  for (int i = 1; i < m.nbodies; ++i) f[i] = Force(Vector6(randomVector(6, rng) * 5.0));
  return f;
}

// Σ J_iᵀ W_i with J_i the body Jacobian of body i's own frame: the generalized force of the wrenches.
VectorX jacobianTransposeTimesWrenches(const Model& m, Data& d, const VectorX& q, const ExternalForces& f) {
  forwardKinematics(m, d, q);
  Matrix6X J(6, m.nv);
  VectorX tau = VectorX::Zero(m.nv);
  for (int i = 1; i < m.nbodies; ++i) {
    frameJacobian(m, d, m.frameIndex(m.body_name[i]), ReferenceFrame::Body, J);
    tau += J.transpose() * f[i].toVector();
  }
  return tau;
}

}  // namespace

TEST_P(TreeDynamics, MassMatrixTimesAccelerationPlusBiasIsRnea) {
  const Model& m = nm().model;
  Data d(m);
  std::mt19937 rng(21);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX q = randomConfiguration(m, rng);
    const VectorX v = randomVector(m.nv, rng), a = randomVector(m.nv, rng);
    const VectorX tau = rnea(m, d, q, v, a);
    const MatrixX M = crba(m, d, q);
    const VectorX nle = nonLinearEffects(m, d, q, v);
    EXPECT_LT(relErr(M * a + nle, tau), kTol) << nm().name;
    EXPECT_LT(relErr(M, M.transpose()), 1e-14);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixX>(M).eigenvalues().minCoeff(), 0.0) << nm().name;
  }
}

// The world-frame recursion of massMatrixAndRnea against the body-frame RNEA (no placement is shared:
// each computes its own), with external wrenches, and its M against crba's.
TEST_P(TreeDynamics, OnePassMassMatrixAndRneaEqualCrbaAndRnea) {
  const Model& m = nm().model;
  Data d(m), d_ref(m);
  std::mt19937 rng(22);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX q = randomConfiguration(m, rng);
    const VectorX v = randomVector(m.nv, rng), a = randomVector(m.nv, rng);
    const ExternalForces f = randomWrenches(m, rng);
    for (const ExternalForces* fe : {static_cast<const ExternalForces*>(nullptr), &f}) {
      massMatrixAndRnea(m, d, q, v, a, fe);
      const VectorX tau = rnea(m, d_ref, q, v, a, fe);
      const MatrixX M = crba(m, d_ref, q);
      EXPECT_LT(relErr(d.tau, tau), 1e-12) << nm().name << (fe ? " with wrenches" : "");
      EXPECT_LT(relErr(d.M, M), 1e-14) << nm().name;
    }
  }
}

TEST_P(TreeDynamics, CrbaColumnsAreRneaWithUnitAccelerations) {
  const Model& m = nm().model;
  Data d(m);
  std::mt19937 rng(22);
  const VectorX q = randomConfiguration(m, rng);
  const MatrixX M = crba(m, d, q);
  const VectorX g = generalizedGravity(m, d, q);
  const VectorX zero = VectorX::Zero(m.nv);
  for (int k = 0; k < m.nv; ++k) {
    const VectorX e = VectorX::Unit(m.nv, k);
    EXPECT_LT(relErr(M.col(k), rnea(m, d, q, zero, e) - g), kTol) << nm().name << " column " << k;
  }
  // Gravity alone: RNEA at rest.
  EXPECT_LT(relErr(g, rnea(m, d, q, zero, zero)), 1e-14);
}

TEST_P(TreeDynamics, AbaEqualsCrbaSolve) {
  const Model& m = nm().model;
  Data d(m);
  std::mt19937 rng(23);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX q = randomConfiguration(m, rng);
    const VectorX v = randomVector(m.nv, rng), tau = randomVector(m.nv, rng) * 10.0;
    const MatrixX M = crba(m, d, q);
    const VectorX nle = nonLinearEffects(m, d, q, v);
    const VectorX expected = M.llt().solve(tau - nle);
    EXPECT_LT(relErr(aba(m, d, q, v, tau), expected), kTol) << nm().name;
    // And RNEA of the result returns the torque.
    EXPECT_LT(relErr(rnea(m, d, q, v, d.ddq), tau), kTol) << nm().name;
  }
}

TEST_P(TreeDynamics, ExternalWrenchesEnterThroughJacobianTranspose) {
  const Model& m = nm().model;
  Data d(m);
  std::mt19937 rng(24);
  const VectorX q = randomConfiguration(m, rng);
  const VectorX v = randomVector(m.nv, rng), a = randomVector(m.nv, rng);
  const ExternalForces f = randomWrenches(m, rng);
  const VectorX jtf = jacobianTransposeTimesWrenches(m, d, q, f);
  const VectorX tau0 = rnea(m, d, q, v, a);
  const VectorX tau = rnea(m, d, q, v, a, &f);
  EXPECT_LT(relErr(tau, tau0 - jtf), kTol) << nm().name;
  const MatrixX M = crba(m, d, q);
  const VectorX nle = nonLinearEffects(m, d, q, v);
  const VectorX expected = M.llt().solve(tau0 - nle + jtf);
  EXPECT_LT(relErr(aba(m, d, q, v, tau0, &f), expected), kTol) << nm().name;
}

TEST_P(TreeDynamics, KineticEnergyIsHalfVtMv) {
  const Model& m = nm().model;
  Data d(m);
  std::mt19937 rng(25);
  const VectorX q = randomConfiguration(m, rng);
  const VectorX v = randomVector(m.nv, rng);
  const double T = kineticEnergy(m, d, q, v);
  const MatrixX M = crba(m, d, q);
  EXPECT_NEAR(T, 0.5 * v.dot(M * v), 1e-12 * std::max(1.0, T));
}

namespace {
// dexp⁻¹_Θ(V) to the order RK4 needs (Θ = O(dt)): V − ½[Θ, V] + 1/12 [Θ, [Θ, V]].
VectorX dexpInv(const Model& m, const VectorX& theta, const VectorX& v) {
  VectorX out = v;
  for (int i = 1; i < m.nbodies; ++i) {
    if (m.joint_type[i] != JointType::Floating) continue;
    const int iv = m.idx_v[i];
    const Motion T(Vector6(theta.segment<6>(iv))), V(Vector6(v.segment<6>(iv)));
    out.segment<6>(iv) = (V - T.cross(V) * 0.5 + T.cross(T.cross(V)) * (1.0 / 12.0)).toVector();
  }
  return out;
}
}  // namespace

namespace {
// One Runge–Kutta–Munthe-Kaas step of order 4 (plain RK4 for 1-DOF joints) of q̈ = ABA(q, q̇, τ).
void rkmk4Step(const Model& m, Data& d, const VectorX& tau, double dt, VectorX& q, VectorX& v) {
  auto acc = [&](const VectorX& qq, const VectorX& vv) { return VectorX(aba(m, d, qq, vv, tau)); };
  const VectorX a1 = acc(q, v), K1 = v;
  const VectorX v2 = v + 0.5 * dt * a1, th2 = 0.5 * dt * K1;
  const VectorX K2 = dexpInv(m, th2, v2), a2 = acc(integrate(m, q, th2), v2);
  const VectorX v3 = v + 0.5 * dt * a2, th3 = 0.5 * dt * K2;
  const VectorX K3 = dexpInv(m, th3, v3), a3 = acc(integrate(m, q, th3), v3);
  const VectorX v4 = v + dt * a3, th4 = dt * K3;
  const VectorX K4 = dexpInv(m, th4, v4), a4 = acc(integrate(m, q, th4), v4);
  q = integrate(m, q, (dt / 6.0) * (K1 + 2 * K2 + 2 * K3 + K4));
  v += (dt / 6.0) * (a1 + 2 * a2 + 2 * a3 + a4);
}
}  // namespace

TEST_P(TreeDynamics, EnergyRateEqualsJointPowerAlongSimulatedMotion) {
  // Simulate with ABA; at points of the motion, d/dt (T + V) from a fourth-order stencil of
  // energies one and two short steps ahead and behind must equal the power q̇ᵀτ.
  const Model& m = nm().model;
  Data d(m);
  std::mt19937 rng(26);
  VectorX q = randomConfiguration(m, rng);
  VectorX v = randomVector(m.nv, rng);
  const VectorX tau = randomVector(m.nv, rng) * 5.0;
  auto energyAfter = [&](double h) {
    VectorX qq = q, vv = v;
    if (h != 0.0) rkmk4Step(m, d, tau, h, qq, vv);
    return kineticEnergy(m, d, qq, vv) + potentialEnergy(m, d, qq);
  };
  for (int check = 0; check < 4; ++check) {
    const double h = 1e-5;
    const double dEdt =
        (-energyAfter(2 * h) + 8.0 * energyAfter(h) - 8.0 * energyAfter(-h) + energyAfter(-2 * h)) / (12.0 * h);
    const double power = v.dot(tau);
    const double scale = std::max({1.0, std::abs(power), energyAfter(0.0)});
    EXPECT_LT(std::abs(dEdt - power) / scale, kTol)
        << nm().name << " check " << check << ": dE/dt = " << dEdt << ", q̇ᵀτ = " << power;
    for (int s = 0; s < 10; ++s) rkmk4Step(m, d, tau, 1e-4, q, v);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, TreeDynamics, ::testing::Range(0, 5),
                         [](const auto& info) { return treeModels()[info.param].name; });
