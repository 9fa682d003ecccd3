// The geometric analysis of a module (MechanismAnalysis) on the book-dimension models of
// models/spindle/book: dexterity, actuation singularities, stroke-limited ranges and the velocity
// and torque transmission of book Tables 4.3 and 4.5, against the spec notes' derived values
// (ch3-5 §2.2.7, §2.3, §2.4). Where the printed book differs, the test says by how much and why.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "spindle/analysis/mechanism_analysis.hpp"
#include "spindle/error.hpp"
#include "spindle/submechanisms/spu2u1.hpp"
#include "test_models.hpp"

namespace spindle {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Eigen::Vector2d kRoll(1.0, 0.0), kPitch(0.0, 1.0);

HybridModel bookModel(const std::string& name) {
  return loadHybridModel(test::modelPath("spindle/book/" + name + ".urdf"),
                         test::modelPath("spindle/book/" + name + ".yml"));
}

Eigen::Vector2d deg(double roll, double pitch) { return {roll * kDeg, pitch * kDeg}; }

struct Range {
  double lo = 1e300, hi = -1e300;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

// min/max of f over [a, b] degrees along one axis, sampled every 0.01°.
template <typename F>
Range scan(double a, double b, const F& f) {
  Range r;
  const int n = static_cast<int>(std::lround((b - a) / 0.01));
  for (int k = 0; k <= n; ++k) r.add(f(a + (b - a) * k / n));
  return r;
}

TEST(MechanismAnalysis, ReadsTheActuatorLimitsFromTheUrdf) {
  const HybridModel hm = bookModel("ankle_2sprr1u_table_4_1");
  const ActuatorLimits l = actuatorLimits(hm, 0);
  // Table 4.3: 221…331 mm, 754 N, 81 mm/s; u is the stroke from the zero-pose length 265.9683 mm.
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(l.lower[i] * 1e3, 221.0 - 265.9683, 1e-4);
    EXPECT_NEAR(l.upper[i] * 1e3, 331.0 - 265.9683, 1e-4);
    EXPECT_EQ(l.force[i], 754.0);
    EXPECT_EQ(l.speed[i], 0.081);
  }
  EXPECT_THROW(actuatorLimits(hm, 1), ModelError);
}

TEST(MechanismAnalysis, AnkleDexterityAndSingularities) {
  const HybridModel hm = bookModel("ankle_2sprr1u_table_4_1");
  const MechanismAnalysis a(hm.modules[0]);
  const Transmission t = a.transmission(Eigen::Vector2d::Zero());
  // §2.2.7: J = A⁻¹ [rad/mm] and c(J(0, 0)) = 0.53002 (mixed units, as in the book).
  const Eigen::Matrix2d J_book = (Eigen::Matrix2d() << -0.0127228, 0.0127228, -0.0067433, -0.0067433).finished();
  EXPECT_LT((t.J * 1e-3 - J_book).cwiseAbs().maxCoeff(), 6e-8);
  EXPECT_NEAR(t.inverse_condition, 0.53002, 5e-6);
  EXPECT_NEAR(t.determinant, (t.A(0, 0) * t.A(1, 1) - t.A(0, 1) * t.A(1, 0)), 1e-15);

  // Four actuation singularities each for pure pitch and pure roll (book §4.2.6), at the
  // angles the spec notes derive (three decimals).
  const std::vector<double> pitch = a.singularitiesAlong(Eigen::Vector2d::Zero(), kPitch, -179 * kDeg, 179 * kDeg);
  const std::vector<double> roll = a.singularitiesAlong(Eigen::Vector2d::Zero(), kRoll, -179 * kDeg, 179 * kDeg);
  const double pitch_book[] = {-94.378, 62.600, 85.622, 108.644};
  const double roll_book[] = {-94.906, -85.094, 85.094, 94.906};
  ASSERT_EQ(pitch.size(), 4u);
  ASSERT_EQ(roll.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(pitch[i] / kDeg, pitch_book[i], 5e-4);
    EXPECT_NEAR(roll[i] / kDeg, roll_book[i], 5e-4);
    EXPECT_LT(a.transmission(deg(0, pitch[i] / kDeg)).inverse_condition, 1e-9);
  }
  // The nearest singularity from the zero pose is no farther than the pure-pitch one at 62.6°.
  const double d = a.distanceToSingularity(Eigen::Vector2d::Zero(), 100 * kDeg);
  EXPECT_LE(d, pitch[1] + 1e-9);
  EXPECT_GT(d, 30 * kDeg);
  std::printf("2-SPRR+1U: nearest actuation singularity from (0, 0): %.3f°\n", d / kDeg);
}

TEST(MechanismAnalysis, AnkleStrokeLimitedRanges) {
  const HybridModel hm = bookModel("ankle_2sprr1u_table_4_1");
  const MechanismAnalysis a(hm.modules[0]);
  const ActuatorLimits l = actuatorLimits(hm, 0);
  // §2.2.7: pure pitch −51.76°…45.13° from the stroke alone (the ROM −51.5°…45° of Table 4.3
  // lies just inside; the notes cut the digits, −51.7698° reads −51.76). Pure roll is not limited by the stroke: it
  // ends at the singularities ±85.094°, so the roll ROM ±57° comes from the passive joints.
  const Interval pitch = a.feasibleInterval(Eigen::Vector2d::Zero(), kPitch, l, 3.0);
  EXPECT_NEAR(pitch.lower / kDeg, -51.765, 0.005);
  EXPECT_NEAR(pitch.upper / kDeg, 45.13, 0.005);
  // The ends are where a rod reaches its stroke end: 331 mm at the low end, 221 mm at the high.
  EXPECT_NEAR(a.actuated(pitch.lower * kPitch)[0], l.upper[0], 1e-10);
  EXPECT_NEAR(a.actuated(pitch.upper * kPitch)[0], l.lower[0], 1e-10);
  const Interval roll = a.feasibleInterval(Eigen::Vector2d::Zero(), kRoll, l, 3.0);
  EXPECT_NEAR(roll.lower / kDeg, -85.094, 5e-4);
  EXPECT_NEAR(roll.upper / kDeg, 85.094, 5e-4);
  // Outside the strokes the start itself is refused.
  EXPECT_THROW(a.feasibleInterval(deg(0, 50), kPitch, l, 1.0), NumericalError);
}

TEST(MechanismAnalysis, AnkleVelocityAndTorqueTransmission) {
  const HybridModel hm = bookModel("ankle_2sprr1u_table_4_1");
  const MechanismAnalysis a(hm.modules[0]);
  const ActuatorLimits l = actuatorLimits(hm, 0);  // 754 N, 81 mm/s
  const Range pitch_speed = scan(-51.5, 45, [&](double p) { return a.maxSpeed(deg(0, p), kPitch, l) / kDeg; });
  const Range pitch_torque = scan(-51.5, 45, [&](double p) { return a.maxEffort(deg(0, p), kPitch, l); });
  const Range roll_speed = scan(-57, 57, [&](double r) { return a.maxSpeed(deg(r, 0), kRoll, l) / kDeg; });
  const Range roll_torque = scan(-57, 57, [&](double r) { return a.maxEffort(deg(r, 0), kRoll, l); });
  std::printf("2-SPRR+1U pitch %.2f…%.2f °/s, %.2f…%.2f Nm; roll %.2f…%.2f °/s, %.2f…%.2f Nm\n", pitch_speed.lo,
              pitch_speed.hi, pitch_torque.lo, pitch_torque.hi, roll_speed.lo, roll_speed.hi, roll_torque.lo,
              roll_torque.hi);
  // §2.2.7 (derived from Table 4.1 with 754 N and 81 mm/s).
  EXPECT_NEAR(pitch_speed.lo, 61.02, 0.006);
  EXPECT_NEAR(pitch_speed.hi, 153.54, 0.006);
  EXPECT_NEAR(pitch_torque.lo, 45.58, 0.006);
  EXPECT_NEAR(pitch_torque.hi, 114.69, 0.006);
  EXPECT_NEAR(roll_speed.lo, 117.96, 0.006);
  EXPECT_NEAR(roll_speed.hi, 212.57, 0.006);
  EXPECT_NEAR(roll_torque.lo, 31.84, 0.006);
  EXPECT_NEAR(roll_torque.hi, 59.26, 0.006);
  // The printed Table 4.3: the speeds match (61–154 °/s pitch) but the torques 43.8–110.1 Nm
  // pitch and 30.6–57 Nm roll are 0.961 of these, i.e. F ≈ 725 N instead of the 754 N printed.
  // For pure pitch the power balance τ φ̇ = 2 F v holds exactly, and the book's own pairs give
  // 117.5 W against 2 · 754 N · 0.081 m/s = 122.1 W.
  EXPECT_NEAR(110.1 / pitch_torque.hi, 0.961, 0.002);
  EXPECT_NEAR(43.8 / pitch_torque.lo, 0.961, 0.002);
  EXPECT_NEAR(57.0 / roll_torque.hi, 0.961, 0.002);
  const Eigen::Vector2d y = deg(0, -20);
  EXPECT_NEAR(a.maxEffort(y, kPitch, l) * a.maxSpeed(y, kPitch, l), 2 * 754 * 0.081, 1e-9);
}

TEST(MechanismAnalysis, TorsoTable45) {
  const HybridModel hm = bookModel("torso_2spu1u_table_4_4");
  const MechanismAnalysis a(hm.modules[0]);
  const ActuatorLimits l = actuatorLimits(hm, 0);  // 195…284 mm, 2716 N, 291 mm/s
  // Pitch over the ROM −25°…29°: velocity 183.86…238.64 °/s, torque 379.52…492.59 Nm (§2.3);
  // the book's Table 4.5 prints 184–238 °/s and 380–493 Nm.
  const Range pitch_speed = scan(-25, 29, [&](double p) { return a.maxSpeed(deg(0, p), kPitch, l) / kDeg; });
  const Range pitch_torque = scan(-25, 29, [&](double p) { return a.maxEffort(deg(0, p), kPitch, l); });
  EXPECT_NEAR(pitch_speed.lo, 183.86, 0.006);
  EXPECT_NEAR(pitch_speed.hi, 238.64, 0.006);
  EXPECT_NEAR(pitch_torque.lo, 379.52, 0.006);
  EXPECT_NEAR(pitch_torque.hi, 492.59, 0.006);
  EXPECT_NEAR(std::round(pitch_speed.lo), 184, 0);
  EXPECT_NEAR(std::round(pitch_torque.hi), 493, 0);
  // Roll over ±36°: 208.26…241.27 °/s and 284.63…375.39 Nm. The book prints 208–400 °/s and
  // 285–386 Nm: the minima match, the maxima cannot be reproduced from Table 4.4; and ±36° is
  // not reachable at all with the 195 mm stroke end (d₂ = 192.02 mm at 36°, below).
  const Range roll_speed = scan(-36, 36, [&](double r) { return a.maxSpeed(deg(r, 0), kRoll, l) / kDeg; });
  const Range roll_torque = scan(-36, 36, [&](double r) { return a.maxEffort(deg(r, 0), kRoll, l); });
  EXPECT_NEAR(roll_speed.lo, 208.26, 0.006);
  EXPECT_NEAR(roll_speed.hi, 241.27, 0.006);
  EXPECT_NEAR(roll_torque.lo, 284.63, 0.006);
  EXPECT_NEAR(roll_torque.hi, 375.39, 0.006);
  std::printf("2-SPU+1U torso pitch %.2f…%.2f °/s, %.2f…%.2f Nm; roll %.2f…%.2f °/s, %.2f…%.2f Nm\n", pitch_speed.lo,
              pitch_speed.hi, pitch_torque.lo, pitch_torque.hi, roll_speed.lo, roll_speed.hi, roll_torque.lo,
              roll_torque.hi);
  // Stroke-limited ranges: pitch −28.77°…31.99°, roll ±33.86° (so the printed ±36° is outside;
  // the notes cut the digits: −28.7786° reads −28.77).
  const Interval pitch = a.feasibleInterval(Eigen::Vector2d::Zero(), kPitch, l, 3.0);
  const Interval roll = a.feasibleInterval(Eigen::Vector2d::Zero(), kRoll, l, 3.0);
  EXPECT_NEAR(pitch.lower / kDeg, -28.775, 0.005);
  EXPECT_NEAR(pitch.upper / kDeg, 31.99, 0.005);
  EXPECT_NEAR(roll.lower / kDeg, -33.86, 0.005);
  EXPECT_NEAR(roll.upper / kDeg, 33.86, 0.005);
  EXPECT_LT(a.actuated(deg(36, 0))[1], l.lower[1]);
  // Singularities: pure pitch at −83.180° and 96.820°, none for pure roll.
  const std::vector<double> sp = a.singularitiesAlong(Eigen::Vector2d::Zero(), kPitch, -179 * kDeg, 179 * kDeg);
  ASSERT_EQ(sp.size(), 2u);
  EXPECT_NEAR(sp[0] / kDeg, -83.180, 5e-4);
  EXPECT_NEAR(sp[1] / kDeg, 96.820, 5e-4);
  EXPECT_TRUE(a.singularitiesAlong(Eigen::Vector2d::Zero(), kRoll, -179 * kDeg, 179 * kDeg).empty());
}

TEST(MechanismAnalysis, SpuAnkleTable46) {
  const HybridModel hm = bookModel("ankle_2spu1u_table_4_6");
  const auto* spu = dynamic_cast<const Spu2u1Module*>(hm.modules[0].get());
  ASSERT_NE(spu, nullptr);
  // §2.4: IK [mm] of the 2-SPU+1U comparison ankle (Table 4.1's points, r = 0).
  const struct {
    double roll, pitch, d1, d2;
  } rows[] = {{0, 0, 295.5309, 295.5309},   {10, 0, 288.6566, 302.3494},  {0, 20, 271.2563, 271.2563},
              {0, -20, 318.5492, 318.5492}, {20, 30, 247.6833, 275.8427}, {-30, -40, 351.8698, 313.4661}};
  for (const auto& r : rows) {
    const Eigen::Vector2d d = spu->rodLengths(deg(r.roll, r.pitch)) * 1e3;
    EXPECT_NEAR(d[0], r.d1, 6e-5) << r.roll << "°, " << r.pitch << "°";
    EXPECT_NEAR(d[1], r.d2, 6e-5) << r.roll << "°, " << r.pitch << "°";
  }
  const MechanismAnalysis a(hm.modules[0]);
  const Eigen::Matrix2d A_book = (Eigen::Matrix2d() << -39.42329, -68.99076, 39.42329, -68.99076).finished();
  EXPECT_LT((a.transmission(Eigen::Vector2d::Zero()).A * 1e3 - A_book).cwiseAbs().maxCoeff(), 6e-6);
  // Stroke-limited: pitch from −32.22° up to the singularity at 85.622° (the stroke sets no upper
  // limit), roll ±64.75°. Singularities: pure pitch −94.378° and 85.622°, pure roll ±85.094°
  // and ±94.906° — those of the 2-SPRR+1U that do not depend on the offset link.
  const ActuatorLimits l = actuatorLimits(hm, 0);
  const Interval pitch = a.feasibleInterval(Eigen::Vector2d::Zero(), kPitch, l, 3.0);
  const Interval roll = a.feasibleInterval(Eigen::Vector2d::Zero(), kRoll, l, 3.0);
  EXPECT_NEAR(pitch.lower / kDeg, -32.22, 0.005);
  EXPECT_NEAR(pitch.upper / kDeg, 85.622, 5e-4);
  EXPECT_NEAR(roll.lower / kDeg, -64.75, 0.005);
  EXPECT_NEAR(roll.upper / kDeg, 64.75, 0.005);
  const std::vector<double> sp = a.singularitiesAlong(Eigen::Vector2d::Zero(), kPitch, -179 * kDeg, 179 * kDeg);
  const std::vector<double> sr = a.singularitiesAlong(Eigen::Vector2d::Zero(), kRoll, -179 * kDeg, 179 * kDeg);
  ASSERT_EQ(sp.size(), 2u);
  ASSERT_EQ(sr.size(), 4u);
  EXPECT_NEAR(sp[0] / kDeg, -94.378, 5e-4);
  EXPECT_NEAR(sp[1] / kDeg, 85.622, 5e-4);
  EXPECT_NEAR(sr[0] / kDeg, -94.906, 5e-4);
  EXPECT_NEAR(sr[1] / kDeg, -85.094, 5e-4);
}

TEST(MechanismAnalysis, SpeedAndEffortFollowFromTheJacobian) {
  // Independent of the book: at a random configuration, the limiting actuator of maxSpeed runs at
  // exactly its limit and no other exceeds it; likewise for maxEffort with τ_u = Jᵀ τ_y.
  const HybridModel hm = bookModel("ankle_2sprr1u_table_4_1");
  const MechanismAnalysis a(hm.modules[0]);
  const ActuatorLimits l = actuatorLimits(hm, 0);
  std::mt19937 rng(5);
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector2d y = test::randomVector(2, rng) * 0.5;
    const Eigen::Vector2d e = test::randomVector(2, rng).normalized();
    const Transmission t = a.transmission(y);
    const double s = a.maxSpeed(y, e, l);
    const Eigen::Vector2d ud = t.A * (s * e);
    EXPECT_NEAR(ud.cwiseAbs().maxCoeff(), 0.081, 1e-15);
    const double f = a.maxEffort(y, e, l);
    const Eigen::Vector2d tau_u = t.J.transpose() * (f * e);
    EXPECT_NEAR(tau_u.cwiseAbs().maxCoeff(), 754.0, 1e-9);
    EXPECT_LT((t.A.transpose() * tau_u - f * e).norm(), 1e-9);  // power balance τ_y = Aᵀ τ_u
    const Eigen::Vector2d sv = Eigen::JacobiSVD<Eigen::Matrix2d>(Eigen::Matrix2d(t.A)).singularValues();
    EXPECT_NEAR(t.inverse_condition, sv[1] / sv[0], 1e-12);
  }
}

TEST(MechanismAnalysis, BadInput) {
  const HybridModel hm = bookModel("ankle_2sprr1u_table_4_1");
  const MechanismAnalysis a(hm.modules[0]);
  const ActuatorLimits l = actuatorLimits(hm, 0);
  EXPECT_THROW(a.maxSpeed(Eigen::Vector2d::Zero(), Eigen::Vector3d(1, 0, 0), l), ModelError);
  EXPECT_THROW(a.maxSpeed(Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), l), ModelError);
  try {
    (void)a.transmission(deg(0, 179.9));
    SUCCEED();  // the ankle closes everywhere on the nearest branch; what matters is no NaN
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("ankle_2sprr1u_table_4_1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace spindle
