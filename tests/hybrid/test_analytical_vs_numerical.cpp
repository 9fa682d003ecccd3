// The same robot with analytical and with NUMERICAL modules: the RH5 leg of DFKI's HyRoDyn
// (leg.urdf), with the analytical 1-RRPR and 2-SPRR+1U modules of rh5_single_leg_hybrid.yml against
// every loop closed numerically on the same tree (rh5_leg_tree_numerical.yml). Spanning-tree state
// and actuator forces must agree to 1e-10.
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

TEST(AnalyticalVsNumerical, RH5LegStateJacobianBiasAndForces) {
  const HybridModel& an = byName("rh5_leg_dfki_analytical");
  const HybridModel& nu = byName("rh5_leg_tree_numerical");
  ASSERT_EQ(an.modules[1]->typeName(), "1-RRPR");
  ASSERT_EQ(an.modules[3]->typeName(), "2-SPRR+1U");
  ASSERT_EQ(nu.modules[3]->typeName(), "NUMERICAL");
  std::mt19937 rng(41);
  for (int trial = 0; trial < 50; ++trial) {
    HybridData da(an), dn(nu);
    const VectorX y = randomY(an, rng, 0.5);
    const VectorX yd = randomVector(an.m, rng), ydd = randomVector(an.m, rng);
    inverseDynamics(an, da, y, yd, ydd);
    inverseDynamics(nu, dn, y, yd, ydd);
    EXPECT_LT((da.q - dn.q).cwiseAbs().maxCoeff(), 1e-10) << "trial " << trial;
    EXPECT_LT((da.qd - dn.qd).cwiseAbs().maxCoeff(), 1e-10);  // G ẏ
    EXPECT_LT((da.qdd - dn.qdd).cwiseAbs().maxCoeff(), 1e-9);  // G ÿ + g
    for (int i = 0; i < an.moduleCount(); ++i) {
      EXPECT_LT((da.modules[i].G - dn.modules[i].G).cwiseAbs().maxCoeff(), 1e-10) << "module " << i;
      EXPECT_LT((da.modules[i].g - dn.modules[i].g).cwiseAbs().maxCoeff(), 1e-9) << "module " << i;
    }
    EXPECT_LT(relErr(da.tau_u, dn.tau_u), 1e-10);
  }
}
