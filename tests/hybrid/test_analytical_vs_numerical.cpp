// The same robot with analytical and with NUMERICAL modules: the RH5 leg of DFKI's HyRoDyn
// (leg.urdf) and the RH5 legs with a free flyer (arc-opt-wbc), with the analytical 1-RRPR and
// 2-SPRR+1U modules of the published files against every loop closed numerically on the same tree
// (models/spindle/*_numerical.yml). Spanning-tree state, G, g and actuator forces agree to 1e-10.
#include <gtest/gtest.h>

#include "hybrid_models.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "test_models.hpp"

using namespace spindle;
using namespace spindle::test;

namespace {
const HybridModel& byName(const std::string& name) {
  for (const NamedHybrid& h : hybridModels())
    if (h.name == name) return h.model;
  throw std::runtime_error("no hybrid test model " + name);
}
}  // namespace

void compare(const HybridModel& an, const HybridModel& nu) {
  int analytical = 0;
  for (const auto& mod : an.modules) analytical += mod->typeName() == "1-RRPR" || mod->typeName() == "2-SPRR+1U";
  EXPECT_GE(analytical, 3);
  for (const auto& mod : nu.modules) EXPECT_TRUE(mod->isSerial() || mod->typeName() == "NUMERICAL");
  std::mt19937 rng(41);
  for (int trial = 0; trial < 50; ++trial) {
    HybridData da(an), dn(nu);
    const VectorX y = randomY(an, rng, 0.5);
    ASSERT_EQ(an.m, nu.m);
    const VectorX yd = randomVector(an.m, rng), ydd = randomVector(an.m, rng);
    inverseDynamics(an, da, y, yd, ydd);
    inverseDynamics(nu, dn, y, yd, ydd);
    EXPECT_LT((da.q - dn.q).cwiseAbs().maxCoeff(), 1e-10) << "trial " << trial;
    EXPECT_LT((da.qd - dn.qd).cwiseAbs().maxCoeff(), 1e-10);   // G ẏ
    EXPECT_LT((da.qdd - dn.qdd).cwiseAbs().maxCoeff(), 1e-9);  // G ÿ + g
    for (int i = 0; i < an.moduleCount(); ++i) {
      EXPECT_LT((da.modules[i].G - dn.modules[i].G).cwiseAbs().maxCoeff(), 1e-10) << "module " << i;
      EXPECT_LT((da.modules[i].g - dn.modules[i].g).cwiseAbs().maxCoeff(), 1e-9) << "module " << i;
    }
    EXPECT_LT(relErr(da.tau_u, dn.tau_u), 1e-10);
  }
}

TEST(AnalyticalVsNumerical, RH5Leg) { compare(byName("rh5_leg_dfki_analytical"), byName("rh5_leg_tree_numerical")); }
TEST(AnalyticalVsNumerical, RH5LegsWithFreeFlyer) {
  compare(byName("rh5_legs_analytical"), byName("rh5_legs_numerical"));
}
