// RH5v2 from the published files (rh5v2_hybrid.urdf + rh5v2_hybrid.yml): fixed base, 2-SPU+1U
// torso, lambda elbows, TRANSMISSION head and the two 2-SU[RRPR]+1U wrists. Sizes (book Table 9.2:
// n/m/p = 61/20/20; the file has no free-flyer module), loop closure against finite differences,
// inverse then forward dynamics; and the same with a floating base (models/spindle/
// rh5v2_floating_base.yml: the file plus a 3T+3R module, 67/26/20); against the same robot with
// NUMERICAL wrists (models/spindle/rh5v2_numerical_wrists.yml).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "hybrid_models.hpp"
#include "spindle/algorithms/configuration.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "spindle/hybrid/hybrid_data.hpp"
#include "test_models.hpp"

using namespace spindle;
using namespace spindle::test;

namespace {

const HybridModel& rh5v2() {
  static const HybridModel hm = loadHybridModel(modelPath("arc-opt-wbc/models/rh5v2/urdf/rh5v2_hybrid.urdf"),
                                                modelPath("arc-opt-wbc/models/rh5v2/hyrodyn/rh5v2_hybrid.yml"));
  return hm;
}

const HybridModel& rh5v2FloatingBase() {
  static const HybridModel hm = loadHybridModel(modelPath("arc-opt-wbc/models/rh5v2/urdf/rh5v2_hybrid.urdf"),
                                                modelPath("spindle/rh5v2_floating_base.yml"));
  return hm;
}

VectorX fd(const std::function<VectorX(double)>& f, double h = 1e-4) {
  return (-f(2 * h) + 8.0 * f(h) - 8.0 * f(-h) + f(-2 * h)) / (12.0 * h);
}

constexpr double kScale = 0.3;

}  // namespace

TEST(Rh5v2, SizesAndModules) {
  const HybridModel& hm = rh5v2();
  EXPECT_EQ(hm.n(), 61);
  EXPECT_EQ(hm.m, 20);
  EXPECT_EQ(hm.p, 20);
  EXPECT_FALSE(hm.tree.floating_base);
  // Loops: torso 2, elbows 1 + 1, wrists 4 + 4.
  EXPECT_EQ(hm.loops, 12);
  int wrists = 0;
  for (const auto& mod : hm.modules) {
    if (mod->typeName() == "2-SU[RRPR]+1U") ++wrists;
    EXPECT_NE(mod->typeName(), "NUMERICAL") << mod->spec().label();
  }
  EXPECT_EQ(wrists, 2) << "both wrists closed analytically";
  for (const std::string& w : hm.warnings) std::printf("warning: %s\n", w.c_str());
}

TEST(Rh5v2, LoopClosureMatchesFiniteDifferences) {
  const HybridModel& hm = rh5v2();
  std::mt19937 rng(41);
  for (int trial = 0; trial < 3; ++trial) {
    HybridData hd(hm), probe(hm);
    const VectorX y = randomY(hm, rng, kScale);
    const VectorX yd = randomVector(hm.m, rng);
    const VectorX zero = VectorX::Zero(hm.m);
    systemState(hm, hd, y, yd, zero);
    const VectorX qd_fd = fd([&](double t) {
      systemState(hm, probe, VectorX(y + t * yd), zero, zero);
      return difference(hm.tree, hd.q, probe.q);
    });
    EXPECT_LT(relErr(hd.qd, qd_fd), 1e-8);
    const VectorX g_fd = fd([&](double t) {
      systemState(hm, probe, VectorX(y + t * yd), yd, zero);
      return VectorX(probe.qd);
    });
    EXPECT_LT(relErr(hd.qdd, g_fd), 1e-7);
  }
}

TEST(Rh5v2, InverseThenForwardDynamics) {
  const HybridModel& hm = rh5v2();
  HybridData hd(hm);
  std::mt19937 rng(42);
  double worst = 0.0, worst_u = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX y = randomY(hm, rng, kScale);
    const VectorX yd = randomVector(hm.m, rng), ydd = randomVector(hm.m, rng);
    inverseDynamics(hm, hd, y, yd, ydd);
    const VectorX tau_y = hd.tau_y, tau_u = hd.tau_u;
    forwardDynamicsIndependent(hm, hd, y, yd, tau_y);
    EXPECT_LT(relErr(hd.ydd, ydd), 1e-9);
    worst = std::max(worst, relErr(hd.ydd, ydd));
    // Fixed base, p = m: the actuator forces alone give the same accelerations.
    forwardDynamics(hm, hd, y, yd, tau_u);
    EXPECT_LT(relErr(hd.ydd, ydd), 1e-9);
    worst_u = std::max(worst_u, relErr(hd.ydd, ydd));
  }
  std::printf("RH5v2: inverse -> forward dynamics, max rel. error of ydd = %.2e (from tau_y), %.2e (from tau_u)\n",
              worst, worst_u);
}

TEST(Rh5v2FloatingBase, SizesAndInverseThenForwardDynamics) {
  const HybridModel& hm = rh5v2FloatingBase();
  EXPECT_EQ(hm.n(), 67);
  EXPECT_EQ(hm.m, 26);
  EXPECT_EQ(hm.p, 20);
  EXPECT_TRUE(hm.tree.floating_base);
  EXPECT_EQ(hm.modules[0]->typeName(), "free-flyer");
  HybridData hd(hm);
  std::mt19937 rng(43);
  double worst = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX y = randomY(hm, rng, kScale);
    const VectorX yd = randomVector(hm.m, rng), ydd = randomVector(hm.m, rng);
    inverseDynamics(hm, hd, y, yd, ydd);
    const VectorX tau_y = hd.tau_y;
    forwardDynamicsIndependent(hm, hd, y, yd, tau_y);
    EXPECT_LT(relErr(hd.ydd, ydd), 1e-9);
    worst = std::max(worst, relErr(hd.ydd, ydd));
  }
  std::printf("RH5v2 + floating base: inverse -> forward dynamics, max rel. error of ydd = %.2e\n", worst);
}

TEST(Rh5v2, AgreesWithNumericalWrists) {
  const HybridModel& hm = rh5v2();
  const HybridModel num = loadHybridModel(modelPath("arc-opt-wbc/models/rh5v2/urdf/rh5v2_hybrid.urdf"),
                                          modelPath("spindle/rh5v2_numerical_wrists.yml"));
  ASSERT_EQ(num.n(), 61);
  ASSERT_EQ(num.m, 20);
  int numerical = 0;
  for (const auto& mod : num.modules) numerical += mod->typeName() == "NUMERICAL" ? 1 : 0;
  EXPECT_EQ(numerical, 2);
  HybridData ha(hm), hn(num);
  std::mt19937 rng(44);
  double e_state = 0.0, e_tau = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    const VectorX y = randomY(hm, rng, kScale);
    const VectorX yd = randomVector(hm.m, rng), ydd = randomVector(hm.m, rng);
    systemState(hm, ha, y, yd, ydd);
    systemState(num, hn, y, yd, ydd);
    e_state = std::max({e_state, relErr(ha.q, hn.q), relErr(ha.qd, hn.qd), relErr(ha.qdd, hn.qdd)});
    inverseDynamics(hm, ha, y, yd, ydd);
    inverseDynamics(num, hn, y, yd, ydd);
    e_tau = std::max(e_tau, relErr(ha.tau_u, hn.tau_u));
  }
  EXPECT_LT(e_state, 1e-10);
  EXPECT_LT(e_tau, 1e-9);
  std::printf("RH5v2 analytical vs NUMERICAL wrists: max rel. error q/qd/qdd = %.2e, tau_u = %.2e\n", e_state, e_tau);
}
