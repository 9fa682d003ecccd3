// The hybrid algorithms against independent routes, on every hybrid model: loop closure against
// finite differences, inverse against forward dynamics, power balance across the three coordinate
// sets, mass matrices against kinetic energy and inverse dynamics, Jacobians against velocities.
#include <gtest/gtest.h>

#include "hybrid_models.hpp"
#include "spindle/algorithms/energy.hpp"
#include "spindle/algorithms/jacobian.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "test_models.hpp"

using namespace spindle;
using namespace spindle::test;

namespace {

class Hybrid : public ::testing::TestWithParam<int> {
 protected:
  const NamedHybrid& nh() const { return hybridModels()[GetParam()]; }
};

// y ⊕ t ẏ for the independent coordinates (a free flyer moves on SE(3), through the tree).
VectorX moveY(const HybridModel& hm, const VectorX& y, const VectorX& yd, double t) {
  VectorX out = y + VectorX::Zero(y.size());
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    if (mod.nqy() == mod.m()) {
      out.segment(hm.y_offset[i], mod.m()) += t * yd.segment(hm.yd_offset[i], mod.m());
      continue;
    }
    VectorX q = hm.tree.neutral(), v = VectorX::Zero(hm.n());
    q.segment(hm.q_offset[i], 7) = y.segment(hm.y_offset[i], 7);
    v.segment(hm.v_offset[i], 6) = yd.segment(hm.yd_offset[i], 6);
    out.segment(hm.y_offset[i], 7) = integrate(hm.tree, q, v, t).segment(hm.q_offset[i], 7);
  }
  return out;
}

VectorX fd(const std::function<VectorX(double)>& f, double h = 1e-4) {
  return (-f(2 * h) + 8.0 * f(h) - 8.0 * f(-h) + f(-2 * h)) / (12.0 * h);
}

}  // namespace

TEST_P(Hybrid, SizesAndNames) {
  const HybridModel& hm = nh().model;
  EXPECT_EQ(static_cast<int>(hm.y_names.size()), hm.m);
  EXPECT_EQ(static_cast<int>(hm.u_names.size()), hm.p);
  int n = 0, m = 0, p = 0;
  for (const auto& mod : hm.modules) {
    n += mod->n();
    m += mod->m();
    p += mod->p();
  }
  EXPECT_EQ(n, hm.n());
  EXPECT_EQ(m, hm.m);
  EXPECT_EQ(p, hm.p);
}

TEST_P(Hybrid, LoopClosureJacobianAndBiasMatchFiniteDifferences) {
  const HybridModel& hm = nh().model;
  std::mt19937 rng(31);
  for (int trial = 0; trial < 5; ++trial) {
    // Fresh data: both closures start from the reference, so they follow the same assembly mode.
    HybridData hd(hm), probe(hm);
    const VectorX y = randomY(hm, rng, nh().scale);
    const VectorX yd = randomVector(hm.m, rng);
    const VectorX zero = VectorX::Zero(hm.m);
    systemState(hm, hd, y, yd, zero);
    // q̇ = G ẏ against d/dt γ(y ⊕ t ẏ); q̈ at ÿ = 0 (= g) against d/dt (G ẏ).
    const VectorX qd_fd = fd([&](double t) {
      systemState(hm, probe, moveY(hm, y, yd, t), zero, zero);
      return difference(hm.tree, hd.q, probe.q);
    });
    EXPECT_LT(relErr(hd.qd, qd_fd), 1e-8) << nh().name;
    const VectorX g_fd = fd([&](double t) {
      systemState(hm, probe, moveY(hm, y, yd, t), yd, zero);
      return VectorX(probe.qd);
    });
    EXPECT_LT(relErr(hd.qdd, g_fd), 1e-7) << nh().name;
  }
}

TEST_P(Hybrid, InverseThenForwardDynamicsReturnsTheAcceleration) {
  const HybridModel& hm = nh().model;
  HybridData hd(hm);
  std::mt19937 rng(32);
  for (int trial = 0; trial < 10; ++trial) {
    const VectorX y = randomY(hm, rng, nh().scale);
    const VectorX yd = randomVector(hm.m, rng), ydd = randomVector(hm.m, rng);
    inverseDynamics(hm, hd, y, yd, ydd);
    const VectorX tau_u = hd.tau_u, tau_y = hd.tau_y;
    if (hm.p == hm.m) {
      forwardDynamics(hm, hd, y, yd, tau_u);
      EXPECT_LT(relErr(hd.ydd, ydd), 1e-9) << nh().name;
    }
    forwardDynamicsIndependent(hm, hd, y, yd, tau_y);
    EXPECT_LT(relErr(hd.ydd, ydd), 1e-9) << nh().name;
  }
}

TEST_P(Hybrid, PowerBalanceAcrossCoordinateSets) {
  const HybridModel& hm = nh().model;
  HybridData hd(hm);
  std::mt19937 rng(33);
  for (int trial = 0; trial < 10; ++trial) {
    const VectorX y = randomY(hm, rng, nh().scale);
    inverseDynamics(hm, hd, y, randomVector(hm.m, rng), randomVector(hm.m, rng));
    const double p_tree = hd.tau.dot(hd.qd), p_y = hd.tau_y.dot(hd.yd), p_u = hd.tau_u.dot(hd.ud);
    const double scale = std::max(1.0, std::abs(p_tree));
    EXPECT_NEAR(p_y, p_tree, 1e-10 * scale) << nh().name;
    if (hm.p == hm.m) {
      EXPECT_NEAR(p_u, p_tree, 1e-10 * scale) << nh().name;
    }
  }
}

TEST_P(Hybrid, IndependentMassMatrixFromKineticEnergyAndInverseDynamics) {
  const HybridModel& hm = nh().model;
  HybridData hd(hm), id(hm);
  std::mt19937 rng(34);
  const VectorX y = randomY(hm, rng, nh().scale);
  const MatrixX Hy = independentMassMatrix(hm, hd, y);
  EXPECT_LT(relErr(Hy, Hy.transpose()), 1e-13);
  // ½ ẏᵀ H_y ẏ is the kinetic energy of the tree moving with q̇ = G ẏ.
  const VectorX yd = randomVector(hm.m, rng), zero = VectorX::Zero(hm.m);
  systemState(hm, id, y, yd, zero);
  const double T = kineticEnergy(hm.tree, id.tree, id.q, id.qd);
  EXPECT_NEAR(0.5 * yd.dot(Hy * yd), T, 1e-12 * std::max(1.0, T));
  // Columns: τ_y(ÿ = e_k) − τ_y(0) at rest.
  inverseDynamics(hm, id, y, zero, zero);
  const VectorX tau0 = id.tau_y;
  for (int k = 0; k < hm.m; ++k) {
    inverseDynamics(hm, id, y, zero, VectorX::Unit(hm.m, k));
    EXPECT_LT(relErr(id.tau_y - tau0, Hy.col(k)), 1e-9) << nh().name << " column " << k;
  }
}

namespace {
// The actuation-space velocity (base twist of a free flyer, u̇ of the actuated modules), in y order.
VectorX actuationVelocity(const HybridModel& hm, const HybridData& hd) {
  VectorX w(hm.m);
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    if (mod.p() == 0)
      w.segment(hm.yd_offset[i], mod.m()) = hd.yd.segment(hm.yd_offset[i], mod.m());
    else
      w.segment(hm.yd_offset[i], mod.m()) = hd.ud.segment(hm.u_offset[i], mod.p());
  }
  return w;
}
}  // namespace

TEST_P(Hybrid, ActuationMassMatrixGivesTheKineticEnergyInActuatorRates) {
  const HybridModel& hm = nh().model;
  HybridData hd(hm);
  std::mt19937 rng(35);
  const VectorX y = randomY(hm, rng, nh().scale);
  const VectorX yd = randomVector(hm.m, rng), zero = VectorX::Zero(hm.m);
  systemState(hm, hd, y, yd, zero);
  const VectorX ud = actuationVelocity(hm, hd);
  const double T = kineticEnergy(hm.tree, hd.tree, hd.q, hd.qd);
  const MatrixX Hu = actuationMassMatrix(hm, hd, y);
  EXPECT_NEAR(0.5 * ud.dot(Hu * ud), T, 1e-10 * std::max(1.0, T)) << nh().name;
}

TEST_P(Hybrid, JacobiansInIndependentAndActuationSpace) {
  const HybridModel& hm = nh().model;
  HybridData hd(hm);
  std::mt19937 rng(36);
  const VectorX y = randomY(hm, rng, nh().scale);
  const VectorX yd = randomVector(hm.m, rng), zero = VectorX::Zero(hm.m);
  systemState(hm, hd, y, yd, zero);
  const VectorX ud = actuationVelocity(hm, hd);
  forwardKinematics(hm.tree, hd.tree, hd.q, hd.qd);
  const int frame = static_cast<int>(hm.tree.frames.size()) - 1;
  const Motion v = frameVelocity(hm.tree, hd.tree, frame, ReferenceFrame::WorldAligned);
  Matrix6X Jy(6, hm.m), Ju(6, hm.m);
  frameJacobianIndependent(hm, hd, frame, ReferenceFrame::WorldAligned, Jy);
  EXPECT_LT(relErr(Jy * yd, v.toVector()), 1e-12);
  frameJacobianActuation(hm, hd, frame, ReferenceFrame::WorldAligned, Ju);
  EXPECT_LT(relErr(Ju * ud, v.toVector()), 1e-10);
}

TEST_P(Hybrid, ForwardSystemStateInvertsSystemState) {
  const HybridModel& hm = nh().model;
  std::mt19937 rng(37);
  for (int trial = 0; trial < 5; ++trial) {
    HybridData hd(hm), fwd(hm);
    const VectorX y = randomY(hm, rng, nh().scale);
    const VectorX yd = randomVector(hm.m, rng), ydd = randomVector(hm.m, rng);
    systemState(hm, hd, y, yd, ydd);
    // fwd starts from the reference: the forward map must find the same (physical) branch.
    // Free-flyer coordinates are not actuated: give the forward map the true base state.
    for (int i = 0; i < hm.moduleCount(); ++i)
      if (hm.modules[i]->p() == 0) {
        fwd.modules[i].y = y.segment(hm.y_offset[i], hm.modules[i]->nqy());
      }
    forwardSystemState(hm, fwd, hd.u, hd.ud, hd.udd);
    if (hm.p == hm.m) {
      EXPECT_LT(relErr(fwd.y, y), 1e-10) << nh().name;
      EXPECT_LT(relErr(fwd.yd, yd), 1e-10) << nh().name;
      EXPECT_LT(relErr(fwd.ydd, ydd), 1e-9) << nh().name;
    }
  }
}

TEST_P(Hybrid, ExternalWrenchesAndInverseStatics) {
  const HybridModel& hm = nh().model;
  HybridData hd(hm);
  std::mt19937 rng(38);
  const VectorX y = randomY(hm, rng, nh().scale);
  ExternalForces f(hm.tree.nbodies);
  f.back() = Force(Vector3(0.1, -0.2, 0.3), Vector3(5.0, -3.0, 20.0));
  inverseStatics(hm, hd, y, &f);
  const VectorX tau_u = hd.tau_u, tau_y = hd.tau_y;
  // Holding still: forward dynamics under these forces and wrenches gives no acceleration.
  forwardDynamicsIndependent(hm, hd, y, VectorX::Zero(hm.m), tau_y, &f);
  EXPECT_LT(hd.ydd.cwiseAbs().maxCoeff(), 1e-9) << nh().name;
  // τ_y = G_uᵀ τ_u.
  actuatorForcesFromIndependent(hm, hd, tau_y);
  EXPECT_LT(relErr(hd.tau_u, tau_u), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Models, Hybrid, ::testing::Range(0, static_cast<int>(hybridModels().size())),
                         [](const auto& info) { return hybridModels()[info.param].name; });
