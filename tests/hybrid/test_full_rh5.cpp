// The full RH5 (free flyer, 2-SPU+1U torso and wrists, TRANSMISSION head, lambdas, 2-SPRR+1U
// ankles) from the published files: sizes (book Table 9.2 / 18.1), loop closure against finite
// differences, inverse against forward dynamics, power balance, forward system state.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "hybrid_models.hpp"
#include "spindle/algorithms/configuration.hpp"
#include "spindle/error.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "spindle/hybrid/hybrid_data.hpp"
#include "test_models.hpp"

using namespace spindle;
using namespace spindle::test;

namespace {

const HybridModel& fullRh5() {
  static const HybridModel hm = loadHybridModel(modelPath("arc-opt-wbc/models/rh5/urdf/rh5_hybrid.urdf"),
                                                modelPath("arc-opt-wbc/models/rh5/hyrodyn/rh5_hybrid.yml"));
  return hm;
}

VectorX moveY(const HybridModel& hm, const VectorX& y, const VectorX& yd, double t) {
  VectorX out = y;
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

// Random states near the reference: each coordinate within 30 % of its module's reach.
constexpr double kScale = 0.3;

}  // namespace

TEST(FullRh5, SizesModulesAndLoops) {
  const HybridModel& hm = fullRh5();
  EXPECT_EQ(hm.n(), 83);
  EXPECT_EQ(hm.m, 38);
  EXPECT_EQ(hm.p, 32);
  // Loops: torso 2, wrists 2 + 2, lambdas 4 × 1, ankles 2 + 2 = 14 (Table 18.1's c for RH5;
  // the head transmission and the torso yaw's 5R linkage add no loop to the spanning tree).
  EXPECT_EQ(hm.loops, 14);
  int analytical_spu = 0, transmission = 0;
  for (const auto& mod : hm.modules) {
    if (mod->typeName() == "2-SPU+1U") ++analytical_spu;
    if (mod->typeName() == "TRANSMISSION") ++transmission;
  }
  EXPECT_EQ(analytical_spu, 3) << "torso and both wrists closed analytically";
  EXPECT_EQ(transmission, 1);
  for (const std::string& w : hm.warnings) std::printf("warning: %s\n", w.c_str());
}

TEST(FullRh5, LoopClosureMatchesFiniteDifferences) {
  const HybridModel& hm = fullRh5();
  std::mt19937 rng(41);
  for (int trial = 0; trial < 3; ++trial) {
    HybridData hd(hm), probe(hm);
    const VectorX y = randomY(hm, rng, kScale);
    const VectorX yd = randomVector(hm.m, rng);
    const VectorX zero = VectorX::Zero(hm.m);
    systemState(hm, hd, y, yd, zero);
    const VectorX qd_fd = fd([&](double t) {
      systemState(hm, probe, moveY(hm, y, yd, t), zero, zero);
      return difference(hm.tree, hd.q, probe.q);
    });
    EXPECT_LT(relErr(hd.qd, qd_fd), 1e-8);
    const VectorX g_fd = fd([&](double t) {
      systemState(hm, probe, moveY(hm, y, yd, t), yd, zero);
      return VectorX(probe.qd);
    });
    EXPECT_LT(relErr(hd.qdd, g_fd), 1e-7);
  }
}

TEST(FullRh5, InverseThenForwardDynamicsAndPowerBalance) {
  const HybridModel& hm = fullRh5();
  HybridData hd(hm);
  std::mt19937 rng(42);
  // The free flyer is the first module (6 velocity coordinates, no actuators).
  ASSERT_EQ(hm.modules[0]->p(), 0);
  const int nff = hm.modules[0]->m();
  double worst = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX y = randomY(hm, rng, kScale);
    const VectorX yd = randomVector(hm.m, rng), ydd = randomVector(hm.m, rng);
    inverseDynamics(hm, hd, y, yd, ydd);
    const VectorX tau_y = hd.tau_y, tau_u = hd.tau_u;
    forwardDynamicsIndependent(hm, hd, y, yd, tau_y);
    EXPECT_LT(relErr(hd.ydd, ydd), 1e-9);
    worst = std::max(worst, relErr(hd.ydd, ydd));

    // Power: τᵀq̇ = τ_yᵀẏ, and the actuated part τ_uᵀu̇ = τ_yᵀẏ minus the free flyer's.
    inverseDynamics(hm, hd, y, yd, ydd);
    const double p_tree = hd.tau.dot(hd.qd), p_y = hd.tau_y.dot(hd.yd), p_u = hd.tau_u.dot(hd.ud);
    const double p_ff = hd.tau_y.head(nff).dot(hd.yd.head(nff));
    const double scale = std::max(1.0, std::abs(p_tree));
    EXPECT_NEAR(p_y, p_tree, 1e-10 * scale);
    EXPECT_NEAR(p_u + p_ff, p_y, 1e-10 * scale);

    // With actuator forces τ_u (and the base forces the inverse dynamics asked for as an external
    // wrench being absent), forward dynamics is the same as with τ_y whose base part is zero.
    VectorX tau_y0 = tau_y;
    tau_y0.head(nff).setZero();
    forwardDynamics(hm, hd, y, yd, tau_u);
    const VectorX ydd_u = hd.ydd;
    forwardDynamicsIndependent(hm, hd, y, yd, tau_y0);
    EXPECT_LT(relErr(ydd_u, hd.ydd), 1e-9);
  }
  std::printf("full RH5: inverse -> forward dynamics, max rel. error of ydd = %.2e\n", worst);
}

TEST(FullRh5, ForwardSystemStateInvertsSystemState) {
  const HybridModel& hm = fullRh5();
  std::mt19937 rng(43);
  for (int trial = 0; trial < 3; ++trial) {
    HybridData hd(hm), fwd(hm);
    const VectorX y = randomY(hm, rng, kScale);
    const VectorX yd = randomVector(hm.m, rng), ydd = randomVector(hm.m, rng);
    systemState(hm, hd, y, yd, ydd);
    fwd.modules[0].y = y.segment(hm.y_offset[0], hm.modules[0]->nqy());
    fwd.y = y;
    fwd.yd = yd;
    fwd.ydd = ydd;
    forwardSystemState(hm, fwd, hd.u, hd.ud, hd.udd);
    EXPECT_LT(relErr(fwd.y, y), 1e-10);
    EXPECT_LT(relErr(fwd.yd, yd), 1e-10);
    EXPECT_LT(relErr(fwd.ydd, ydd), 1e-9);
  }
}

// RH5v2 (its wrists are 2SURRPR+1U) is tested in test_rh5v2.cpp.
