// Redundant actuation (p > m, book footnote to eq. 7.39): a lambda whose cylinder angle and piston
// are both actuated. The actuator forces are the minimum-norm ones that produce τ_y.
#include <gtest/gtest.h>

#include "spindle/hybrid/algorithms.hpp"
#include "test_models.hpp"

using namespace spindle;
using namespace spindle::test;

TEST(RedundantActuation, MinimumNormActuatorForces) {
  const HybridModel hm =
      loadHybridModel(dataPath("hybrid/lambda_on_yaw.urdf"), dataPath("hybrid/lambda_redundant.yml"));
  ASSERT_EQ(hm.m, 2);
  ASSERT_EQ(hm.p, 3);
  HybridData hd(hm);
  std::mt19937 rng(61);
  for (int trial = 0; trial < 10; ++trial) {
    VectorX y = hm.neutralY();
    y[0] = 0.5 * randomVector(1, rng)[0];
    y[1] = 0.1 + 0.1 * randomVector(1, rng)[0];
    const VectorX yd = randomVector(hm.m, rng), ydd = randomVector(hm.m, rng);
    inverseDynamics(hm, hd, y, yd, ydd);
    const MatrixX Gu = hd.modules[1].Gu;  // 2×1
    const auto tu = hd.tau_u.segment(hm.u_offset[1], 2);
    const auto ty = hd.tau_y.segment(hm.yd_offset[1], 1);
    // Produces τ_y ...
    EXPECT_LT(relErr(Gu.transpose() * tu, ty), 1e-12);
    // ... with the least norm: τ_u lies in the range of G_u (no component the mechanism absorbs).
    const VectorX normal = (VectorX(2) << -Gu(1, 0), Gu(0, 0)).finished();
    EXPECT_LT(std::abs(normal.dot(tu)), 1e-12 * std::max(1.0, tu.norm()));
    // Power: the actuators deliver what the independent joints receive.
    EXPECT_NEAR(hd.tau_u.dot(hd.ud), hd.tau_y.dot(hd.yd), 1e-10 * std::max(1.0, std::abs(hd.tau_y.dot(hd.yd))));
    // And forward dynamics under these forces returns the accelerations.
    const VectorX tau_u = hd.tau_u;
    forwardDynamics(hm, hd, y, yd, tau_u);
    EXPECT_LT(relErr(hd.ydd, ydd), 1e-9);
  }
}
