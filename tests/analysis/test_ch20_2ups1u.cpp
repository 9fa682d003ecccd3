// The 2UPS-1U orientation mechanism of book chapter 20 (§20.3.2, Table 20.4's GCI-optimal design),
// models/spindle/book/rcm_2ups1u_table_20_4, loaded through the HyRoDyn-style type name "2UPS-1U":
// leg lengths and the inverse condition number κ⁻¹ = σ_min/σ_max of J = ∂ρ/∂(α, β) against the
// spec notes' derived values (ch11-20 §9.2), and the dexterity statistics over the 1-rad disk
// against the book's Table 20.4. The book rounds its design to two decimals, so its statistics are
// reproduced to about ±0.05; where they differ more, the test says so.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "spindle/algorithms/kinematics.hpp"
#include "spindle/analysis/mechanism_analysis.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "test_models.hpp"

namespace spindle {
namespace {

constexpr double kUnit = 0.1;  // one design unit of chapter 20 is 100 mm in the model

const HybridModel& ch20Model() {
  static const HybridModel hm = loadHybridModel(test::modelPath("spindle/book/rcm_2ups1u_table_20_4.urdf"),
                                                test::modelPath("spindle/book/rcm_2ups1u_table_20_4.yml"));
  return hm;
}

// Leg lengths in design units from the closed spanning tree: the distance from each leg's spherical
// joint centre (the Ball link's origin) to its rod end (the Rod link's origin), not from u, so that
// the zero-pose lengths are checked as well.
Eigen::Vector2d legLengths(const HybridModel& hm, HybridData& hd, double alpha, double beta) {
  const Eigen::Vector2d y(alpha, beta);
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  systemState(hm, hd, y, zero, zero);
  forwardKinematics(hm.tree, hd.tree, hd.q);
  Eigen::Vector2d rho;
  for (int i = 0; i < 2; ++i) {
    const std::string leg = std::to_string(i + 1);
    const Vector3 s = framePlacement(hm.tree, hd.tree, hm.tree.frameIndex("Ball" + leg)).p;
    const Vector3 k = framePlacement(hm.tree, hd.tree, hm.tree.frameIndex("Rod" + leg)).p;
    rho[i] = (k - s).norm() / kUnit;
  }
  return rho;
}

TEST(Chapter20Mechanism, LoadsThroughTheUpsAlias) {
  const HybridModel& hm = ch20Model();
  ASSERT_EQ(hm.modules.size(), 1u);
  EXPECT_EQ(hm.m, 2);
  EXPECT_EQ(hm.p, 2);
  EXPECT_EQ(hm.modules[0]->spec().type, "2UPS-1U");
}

TEST(Chapter20Mechanism, LegLengthsAndDexterityAtThePrintedPoses) {
  const HybridModel& hm = ch20Model();
  HybridData hd(hm);
  const MechanismAnalysis analysis(hm.modules[0]);
  struct Pose {
    double alpha, beta, rho1, rho2, kappa;
  };
  // ch11-20 §9.2 (derived from the book's rounded design, four decimals).
  const Pose poses[] = {
      {0.0, 0.0, 3.0689, 3.1839, 0.9790}, {0.3, -0.4, 2.9980, 3.8426, 0.7905}, {0.6, 0.6, 2.0097, 3.0327, 0.5585}};
  for (const Pose& p : poses) {
    const Eigen::Vector2d rho = legLengths(hm, hd, p.alpha, p.beta);
    EXPECT_NEAR(rho[0], p.rho1, 5e-5) << p.alpha << ", " << p.beta;
    EXPECT_NEAR(rho[1], p.rho2, 5e-5) << p.alpha << ", " << p.beta;
    EXPECT_NEAR(analysis.transmission(Eigen::Vector2d(p.alpha, p.beta)).inverse_condition, p.kappa, 5e-5);
  }
}

// Table 20.4 (GCI column): over the roll/pitch disk of radius 1 rad the design has no singularity,
// mean κ⁻¹ 0.79, its maximum 1 and minimum 0.318 at [0.86, 0.51].
TEST(Chapter20Mechanism, DexterityOverTheUnitDisk) {
  const HybridModel& hm = ch20Model();
  const MechanismAnalysis analysis(hm.modules[0]);
  const double det0 = analysis.transmission(Eigen::Vector2d::Zero()).determinant;
  double sum = 0.0;
  double sum2 = 0.0;
  double lo = 2.0;
  double hi = -1.0;
  Eigen::Vector2d at_lo = Eigen::Vector2d::Zero();
  int count = 0;
  int sign_changes = 0;
  for (int i = -50; i <= 50; ++i) {
    for (int j = -50; j <= 50; ++j) {
      const Eigen::Vector2d y(0.02 * i, 0.02 * j);
      if (y.squaredNorm() > 1.0 + 1e-12) continue;
      const Transmission t = analysis.transmission(y);
      if (t.determinant * det0 <= 0.0) ++sign_changes;
      sum += t.inverse_condition;
      sum2 += t.inverse_condition * t.inverse_condition;
      if (t.inverse_condition < lo) {
        lo = t.inverse_condition;
        at_lo = y;
      }
      hi = std::max(hi, t.inverse_condition);
      ++count;
    }
  }
  const double mean = sum / count;
  const double stddev = std::sqrt(std::max(0.0, sum2 / count - mean * mean));
  EXPECT_EQ(sign_changes, 0);      // no actuation singularity inside the disk
  EXPECT_NEAR(mean, 0.79, 0.005);  // the book, two digits
  EXPECT_NEAR(mean, 0.786, 5e-4);  // the spec notes' 0.02 grid, three digits
  EXPECT_NEAR(hi, 1.0, 0.002);
  EXPECT_NEAR(lo, 0.318, 0.005);
  EXPECT_NEAR(at_lo[0], 0.86, 0.03);
  EXPECT_NEAR(at_lo[1], 0.51, 0.04);
  // The book prints a standard deviation of 0.18; the rounded design gives 0.148 on this grid
  // (the spec notes find the same): the printed value is not reproducible from the printed design.
  EXPECT_NEAR(stddev, 0.148, 0.002);
  EXPECT_GT(std::abs(stddev - 0.18), 0.02);
}

}  // namespace
}  // namespace spindle
