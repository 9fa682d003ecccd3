// Book Listing 18.1/18.2: the RH5 leg (dfki-hyrodyn robot/leg/urdf/leg.urdf) with Hip3 = 0.1 rad and
// Knee = 0.2 rad, every other independent joint, velocity and acceleration zero. HyRoDyn printed
//
//   System State Output:  0 0 0 0.1 0.120279 -0.00973191 0.2 -0.0393719 0.0129114 0 0 0
//                         0 0 0 0 0 0 0
//   Inverse Dynamics Output: -1.2033 -0.0178554 -49.4034 36.2226 -1.48666 -1.48665
//   Forward Dynamics output: ~1e-16 ... 1.8e-14
//
// What reproduces to every printed digit, and with what:
//   - the spanning-tree state, all 18 entries, with analytical lambda modules whose parameters are
//     the pivot distances HyRoDyn's rrPr reads from its module URDF: Hip3 from arc-opt-wbc's
//     LLHip3.urdf, Knee from the RH5 design dimensions 340.82 / 85.00 / 273.41 mm. The tree's own
//     geometry (leg.urdf, and arc-opt's LLKnee.urdf) gives Hip3 and Knee entries off in the 6th and
//     5th digit (tests SpanningTreeStateOnLegUrdf, KneeStateNeedsTheDesignDimensions). The printed
//     line has 19 numbers for n = 18; the first "0" has no joint.
//   - the Hip1 and Hip2 forces (every closure);
//   - forward dynamics of the printed forces' own inverse dynamics: zero.
// What does not, with the measured values and the established cause:
//   - the ankle forces: -1.486614 / -1.486616 (analytical 2-SPRR+1U on LLAnkle.urdf, and the
//     NUMERICAL twin models/spindle/rh5_leg_tree_numerical.yml) against -1.48666 / -1.48665. The
//     spanning-tree forces at the ankle joints do not depend on the lambda modules (the ankle stays
//     at q = 0, the shank's pose only depends on Hip3 and Knee); the ankle's actuator forces depend
//     on the model of the rod-end joint at the 1e-4 level (the URDF's angles are rounded to 1e-5
//     rad and leave the rod 1.3e-3 rad off the rod-end circle's tangent): a cut constraining the
//     rod frame's x axis gives -1.486326. The printed pair lies 3e-5 beyond the analytical one, in
//     the reverse order; HyRoDyn's ankle geometry (its unpublished LLAnkle.urdf) is not recoverable.
//   - the Hip3 and Knee forces: -48.0232 / 38.0153 (tree) and -48.0232 / 38.0197 (module
//     parameters) against -49.4034 / 36.2226. Not a closure effect: every closure that reproduces
//     the printed state gives the same forces to 5e-3 N, and the forces equal the virtual-work
//     derivative dV/du of leg.urdf's potential energy along the closed-loop motion. The printed
//     values need dV/dy(Hip3) larger by 0.129 N m and dV/dy(Knee) smaller by 0.127 N m, i.e. a mass
//     distribution other than leg.urdf's (whose Hip1 and Hip2 torques the book does reproduce).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "spindle/algorithms/energy.hpp"
#include "spindle/algorithms/kinematics.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "spindle/io/urdf.hpp"
#include "test_models.hpp"

using namespace spindle;
using namespace spindle::test;

namespace {

const std::string kLegUrdf = "dfki-hyrodyn/robot/leg/urdf/leg.urdf";

// Listing 18.2, without the state line's leading 0 that has no joint (n = 18).
const char* const kPrintedState[18] = {"0",          "0",         "0.1", "0.120279", "-0.00973191", "0.2",
                                       "-0.0393719", "0.0129114", "0",   "0",        "0",           "0",
                                       "0",          "0",         "0",   "0",        "0",           "0"};
const char* const kPrintedForces[6] = {"-1.2033", "-0.0178554", "-49.4034", "36.2226", "-1.48666", "-1.48665"};

double printed(const char* s) { return std::stod(s); }

// The value as HyRoDyn printed it (std::cout, 6 significant digits).
std::string asPrinted(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

// A value "reproduces" a printed entry if it prints the same; a printed 0 is an exact zero of
// HyRoDyn's loop closure, for which spindle's closures leave round-off below 1e-15.
::testing::AssertionResult reproduces(double x, const char* p) {
  if (std::string(p) == "0") {
    if (std::abs(x) < 1e-12) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << x << " is not zero";
  }
  if (asPrinted(x) == p) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << x << " prints as " << asPrinted(x) << ", not " << p;
}

VectorX listingY(const HybridModel& hm) {
  VectorX y = hm.neutralY();
  y[2] = 0.1;  // Hip3
  y[3] = 0.2;  // Knee
  return y;
}

struct Outcome {
  VectorX q, tau, tau_y, tau_u;
};

Outcome listing(const HybridModel& hm) {
  HybridData hd(hm);
  const VectorX zero = VectorX::Zero(hm.m);
  inverseDynamics(hm, hd, listingY(hm), zero, zero);
  return {hd.q, hd.tau, hd.tau_y, hd.tau_u};
}

// Every loop closed numerically on leg.urdf; the ankle's constrained rotation is the rod frame's x.
const HybridModel& treeNumerical() {
  static const HybridModel hm =
      loadHybridModel(modelPath(kLegUrdf), dataPath("hybrid/listing_18_2/leg_tree_numerical_ankle_rx.yml"));
  return hm;
}

// Analytical modules with HyRoDyn's module parameters (see the YAML file).
const HybridModel& moduleParameters() {
  static const HybridModel hm = [] {
    HybridOptions o;
    o.module_urdf_as_given = true;
    return loadHybridModel(modelPath(kLegUrdf), dataPath("hybrid/listing_18_2/leg_hyrodyn_modules.yml"), o);
  }();
  return hm;
}

// The planar lambda of book eqs. 3.21-3.23 / 7.17-7.18 from its three pivot distances, as HyRoDyn's
// rrPr evaluates it: crank angle θ = side·θ0 + y, passive angle and piston displacement relative to
// y = 0. Returns (passive, piston).
Eigen::Vector2d planarLambda(double l1, double l2, double d, double side, double y) {
  const double t0 = std::acos((l1 * l1 + l2 * l2 - d * d) / (2.0 * l1 * l2));
  const auto phi = [&](double t) { return std::atan2(l2 * std::sin(t), l2 * std::cos(t) - l1); };
  const auto len = [&](double t) { return std::sqrt(l1 * l1 + l2 * l2 - 2.0 * l1 * l2 * std::cos(t)); };
  const double t = side * t0 + y;
  return {phi(t) - phi(side * t0), len(t) - len(side * t0)};
}

struct Pivots {
  Vector3 O, B, P, axis;  // crank pivot, cylinder pivot, crank point (piston origin), crank axis
};

Pivots pivotsOf(const std::string& urdf, const std::string& crank, const std::string& cylinder,
                const std::string& piston) {
  const Model m = loadUrdf(urdf);
  Data d(m);
  forwardKinematics(m, d, m.neutral());
  const int c = m.jointIndex(crank);
  return {d.oMi[c].p, d.oMi[m.jointIndex(cylinder)].p, d.oMi[m.jointIndex(piston)].p, d.oMi[c].R * m.axis[c]};
}

// The three distances, either in space (HyRoDyn's rule) or in the plane normal to the crank axis.
Eigen::Vector3d distances(const Pivots& p, bool in_plane) {
  const auto proj = [&](const Vector3& v) { return in_plane ? Vector3(v - p.axis * p.axis.dot(v)) : v; };
  return {proj(p.B - p.O).norm(), proj(p.P - p.O).norm(), proj(p.P - p.B).norm()};
}

}  // namespace

TEST(Listing18_2, SpanningTreeStateWithModuleParameters) {
  const HybridModel& hm = moduleParameters();
  ASSERT_EQ(hm.n(), 18);  // Table 18.1; the printed line has 19 numbers
  ASSERT_EQ(hm.m, 6);
  const Outcome r = listing(hm);
  for (int k = 0; k < 18; ++k)
    EXPECT_TRUE(reproduces(r.q[k], kPrintedState[k])) << "q[" << k << "] " << hm.tree.velocityNames()[k];
}

TEST(Listing18_2, ModuleParameterFilesHoldTheClaimedDistances) {
  // LLHip3_module_distances.urdf carries exactly the pivot distances of arc-opt's LLHip3.urdf.
  const Pivots pub =
      pivotsOf(modelPath("arc-opt-wbc/models/rh5/hyrodyn/LLHip3.urdf"), "LLHip3", "LLHip3_B11", "LLHip3_Act1");
  const Pivots gen =
      pivotsOf(dataPath("hybrid/listing_18_2/LLHip3_module_distances.urdf"), "LLHip3", "LLHip3_B11", "LLHip3_Act1");
  EXPECT_LT((distances(pub, false) - distances(gen, false)).cwiseAbs().maxCoeff(), 1e-12);
  // The published file is not a planar lambda as written: its crank axis is 15° off the cylinder's.
  const Model m = loadUrdf(modelPath("arc-opt-wbc/models/rh5/hyrodyn/LLHip3.urdf"));
  Data d(m);
  forwardKinematics(m, d, m.neutral());
  const int b = m.jointIndex("LLHip3_B11");
  const Vector3 cyl_axis = d.oMi[b].R * m.axis[b];
  EXPECT_NEAR(std::acos(std::abs(cyl_axis.dot(pub.axis))), 0.2618, 1e-3);
  // LLKnee_design.urdf: 340.82 / 85.00 / 273.41 mm.
  const Pivots knee =
      pivotsOf(dataPath("hybrid/listing_18_2/LLKnee_design.urdf"), "LLKnee", "LLKnee_B11", "LLKnee_Act1");
  EXPECT_LT((distances(knee, false) - Eigen::Vector3d(0.34082, 0.085, 0.27341)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Listing18_2, SpanningTreeStateOnLegUrdf) {
  // Closed on leg.urdf itself, Hip3 and Knee are off in the 6th and 5th digit: leg.urdf rounds the
  // pivots to 10 µm (LLHip3_B11 at (0.01812, -0.09, -0.06762) against 0.018117 / -0.067615 in
  // LLHip3.urdf) and places the knee pivot 1.5 mm out of the knee lambda's plane.
  const Outcome r = listing(treeNumerical());
  const double measured[4] = {0.1202810874, -0.00973196962, -0.03937045904, 0.01291298634};
  const int index[4] = {3, 4, 6, 7};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(r.q[index[k]], measured[k], 1e-10) << "q[" << index[k] << "]";
    EXPECT_FALSE(reproduces(r.q[index[k]], kPrintedState[index[k]])) << "q[" << index[k] << "]";
  }
  EXPECT_NEAR(r.q[3] - printed(kPrintedState[3]), 2.1e-6, 1e-7);
  EXPECT_NEAR(r.q[6] - printed(kPrintedState[6]), 1.4e-6, 1e-7);
  // Hip1, Hip2 and the ankle stay at zero exactly as printed.
  for (int k : {0, 1, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17}) EXPECT_TRUE(reproduces(r.q[k], kPrintedState[k])) << k;
  // The numerical closure is the planar triangle of leg.urdf's pivots in the plane of the lambda.
  const Pivots hip = pivotsOf(modelPath(kLegUrdf), "LLHip3", "LLHip3_B11", "LLHip3_Act1");
  const Pivots knee = pivotsOf(modelPath(kLegUrdf), "LLKnee", "LLKnee_B11", "LLKnee_Act1");
  const Eigen::Vector3d h = distances(hip, true), k = distances(knee, true);
  EXPECT_LT((planarLambda(h[0], h[1], h[2], -1.0, 0.1) - Eigen::Vector2d(r.q[3], r.q[4])).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((planarLambda(k[0], k[1], k[2], 1.0, 0.2) - Eigen::Vector2d(r.q[6], r.q[7])).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Listing18_2, KneeStateNeedsTheDesignDimensions) {
  // HyRoDyn's rrPr takes the pivot distances in space. On arc-opt's LLKnee.urdf (= leg.urdf's knee)
  // that gives a third knee state; neither it nor the in-plane one is the printed one. The design
  // dimensions 340.82 / 85.00 / 273.41 mm give it exactly.
  const Pivots knee =
      pivotsOf(modelPath("arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf"), "LLKnee", "LLKnee_B11", "LLKnee_Act1");
  const Eigen::Vector3d space = distances(knee, false), plane = distances(knee, true);
  EXPECT_NEAR(space[0] - plane[0], 3.3e-6, 1e-7);  // the 1.5 mm out-of-plane offset of the pivot
  const Eigen::Vector2d in_space = planarLambda(space[0], space[1], space[2], 1.0, 0.2);
  const Eigen::Vector2d in_plane = planarLambda(plane[0], plane[1], plane[2], 1.0, 0.2);
  const Eigen::Vector2d design = planarLambda(0.34082, 0.085, 0.27341, 1.0, 0.2);
  EXPECT_NEAR(in_space[0], -0.0393686356, 1e-9);
  EXPECT_NEAR(in_space[1], 0.0129167563, 1e-9);
  EXPECT_NEAR(in_plane[0], -0.0393704590, 1e-9);
  EXPECT_NEAR(in_plane[1], 0.0129129863, 1e-9);
  for (const Eigen::Vector2d& v : {in_space, in_plane}) {
    EXPECT_FALSE(reproduces(v[0], kPrintedState[6]));
    EXPECT_FALSE(reproduces(v[1], kPrintedState[7]));
  }
  EXPECT_TRUE(reproduces(design[0], kPrintedState[6]));
  EXPECT_TRUE(reproduces(design[1], kPrintedState[7]));
  // Hip3: the distances of arc-opt's LLHip3.urdf give the printed state; its round design values
  // (114.02 / 364.97 / 297.40 mm, also in HyRoDyn's comments) do not.
  const Eigen::Vector3d hip = distances(
      pivotsOf(modelPath("arc-opt-wbc/models/rh5/hyrodyn/LLHip3.urdf"), "LLHip3", "LLHip3_B11", "LLHip3_Act1"), false);
  const Eigen::Vector2d hip_module = planarLambda(hip[0], hip[1], hip[2], -1.0, 0.1);
  EXPECT_TRUE(reproduces(hip_module[0], kPrintedState[3]));
  EXPECT_TRUE(reproduces(hip_module[1], kPrintedState[4]));
  const Eigen::Vector2d hip_design = planarLambda(0.11402, 0.36497, 0.2974, -1.0, 0.1);
  EXPECT_FALSE(reproduces(hip_design[1], kPrintedState[4])) << hip_design[1];
}

TEST(Listing18_2, Hip1AndHip2ForcesForEveryClosure) {
  for (const HybridModel* hm : {&treeNumerical(), &moduleParameters()}) {
    const Outcome r = listing(*hm);
    EXPECT_TRUE(reproduces(r.tau_u[0], kPrintedForces[0])) << hm->submechanism_file;
    EXPECT_TRUE(reproduces(r.tau_u[1], kPrintedForces[1])) << hm->submechanism_file;
  }
}

TEST(Listing18_2, AnkleForcesDependOnTheRodEndModelNotOnTheLambdas) {
  const Outcome tree = listing(treeNumerical()), mod = listing(moduleParameters());
  // The spanning-tree forces at the ten ankle joints are the same for both models: the shank's pose
  // only depends on Hip3 and Knee (not on the lambda closure), and the ankle stays at q = 0.
  EXPECT_LT((tree.tau.tail(10) - mod.tau.tail(10)).cwiseAbs().maxCoeff(), 1e-12);
  // The ankle's G (its passive rows: the rods' weight) already differs: pitch force 0.220385 N m
  // with the rod-frame-x cut, 0.220428 N m with the analytical module.
  EXPECT_NEAR(tree.tau_y[5], 0.2203854006, 1e-9);
  EXPECT_NEAR(mod.tau_y[5], 0.2204283402, 1e-9);
  // Analytical 2-SPRR+1U on LLAnkle.urdf (rod-end revolute axis = circle tangent made normal to the
  // rod): -1.486614 / -1.486616.
  EXPECT_NEAR(mod.tau_u[4], -1.486614074, 1e-8);
  EXPECT_NEAR(mod.tau_u[5], -1.486616406, 1e-8);
  // Universal cut whose constrained rotation is the rod frame's x axis (0.55° from τ × rod):
  // -1.486326 / -1.486327.
  EXPECT_NEAR(tree.tau_u[4], -1.486325995, 1e-8);
  EXPECT_NEAR(tree.tau_u[5], -1.486327372, 1e-8);
  // Neither is the printed pair; the printed one is 4.6e-5 N (3e-5) beyond the analytical module,
  // and its order (first larger in magnitude) is the reverse of both models'.
  for (const Outcome* r : {&tree, &mod}) {
    EXPECT_FALSE(reproduces(r->tau_u[4], kPrintedForces[4]));
    EXPECT_FALSE(reproduces(r->tau_u[5], kPrintedForces[5]));
    EXPECT_LT(std::abs(r->tau_u[4]), std::abs(r->tau_u[5]));
  }
  EXPECT_NEAR(mod.tau_u[4] - printed(kPrintedForces[4]), 4.6e-5, 2e-6);
  EXPECT_NEAR(mod.tau_u[5] - printed(kPrintedForces[5]), 3.4e-5, 2e-6);
  // The model of the rod end alone moves the forces by 2.9e-4 N: ten times the remaining gap.
  EXPECT_NEAR(tree.tau_u[4] - mod.tau_u[4], 2.88e-4, 1e-5);
}

TEST(Listing18_2, Hip3AndKneeForcesAreNotAClosureEffect) {
  const Outcome tree = listing(treeNumerical()), mod = listing(moduleParameters());
  // Measured: -48.0232 / 38.0153 on leg.urdf's geometry, -48.0232 / 38.0197 with the module
  // parameters that reproduce the printed state. Printed: -49.4034 / 36.2226.
  EXPECT_NEAR(tree.tau_u[2], -48.02318707, 1e-6);
  EXPECT_NEAR(tree.tau_u[3], 38.01530022, 1e-6);
  EXPECT_NEAR(mod.tau_u[2], -48.02320137, 1e-6);
  EXPECT_NEAR(mod.tau_u[3], 38.01967278, 1e-6);
  EXPECT_LT(std::abs(tree.tau_u[2] - mod.tau_u[2]), 5e-3);
  EXPECT_LT(std::abs(tree.tau_u[3] - mod.tau_u[3]), 5e-3);
  for (const Outcome* r : {&tree, &mod}) {
    EXPECT_GT(r->tau_u[2] - printed(kPrintedForces[2]), 1.37);  // printed 2.9 % larger in magnitude
    EXPECT_GT(r->tau_u[3] - printed(kPrintedForces[3]), 1.79);  // printed 4.7 % smaller
  }
}

TEST(Listing18_2, Hip3AndKneeForcesAreTheVirtualWorkOfLegUrdfsGravity) {
  // τ_u = ∂V/∂u with V the potential energy of leg.urdf along the closed-loop motion: independent of
  // how G is computed. Central differences in y, divided by du/dy.
  for (const HybridModel* hm : {&treeNumerical(), &moduleParameters()}) {
    HybridData hd(*hm);
    const VectorX zero = VectorX::Zero(hm->m);
    const auto energy_and_u = [&](const VectorX& y, VectorX& u) {
      systemState(*hm, hd, y, zero, zero);
      u = hd.u;
      return potentialEnergy(hm->tree, hd.tree, hd.q);
    };
    const VectorX y0 = listingY(*hm);
    const Outcome r = listing(*hm);
    for (int k : {2, 3}) {
      const double h = 1e-5;
      VectorX yp = y0, ym = y0, up, um;
      yp[k] += h;
      ym[k] -= h;
      const double dV = (energy_and_u(yp, up) - energy_and_u(ym, um)) / (2.0 * h);
      const double du = (up[k] - um[k]) / (2.0 * h);
      EXPECT_NEAR(dV, r.tau_y[k], 1e-7) << hm->submechanism_file << " y" << k;
      EXPECT_NEAR(dV / du, r.tau_u[k], 1e-5) << hm->submechanism_file << " y" << k;
    }
    // What the printed forces would need with the same actuator Jacobian: dV/dy larger by 0.129
    // N m at Hip3 and smaller by 0.127 N m at the knee.
    HybridData probe(*hm);
    inverseDynamics(*hm, probe, y0, zero, zero);
    const double need3 = printed(kPrintedForces[2]) * probe.modules[1].Gu(0, 0);
    const double need4 = printed(kPrintedForces[3]) * probe.modules[2].Gu(0, 0);
    EXPECT_NEAR(need3 - r.tau_y[2], 0.1292, 2e-3);
    EXPECT_NEAR(need4 - r.tau_y[3], -0.1272, 2e-3);
  }
}

TEST(Listing18_2, ForwardDynamicsOfTheForcesIsZero) {
  for (const HybridModel* hm : {&treeNumerical(), &moduleParameters()}) {
    HybridData hd(*hm);
    const VectorX zero = VectorX::Zero(hm->m), y = listingY(*hm);
    inverseDynamics(*hm, hd, y, zero, zero);
    const VectorX tau_u = hd.tau_u;
    forwardDynamics(*hm, hd, y, zero, tau_u);
    EXPECT_LT(hd.ydd.cwiseAbs().maxCoeff(), 1e-12) << hm->submechanism_file;  // printed: <= 1.8e-14
  }
}

TEST(Listing18_2, PublishedNumericalTwinOnLegUrdf) {
  // models/spindle/rh5_leg_tree_numerical.yml (the ankle cut with the rod-end joint's constrained
  // axis): its lambdas are leg.urdf's, its ankle agrees with the analytical module.
  const HybridModel hm = loadHybridModel(modelPath(kLegUrdf), modelPath("spindle/rh5_leg_tree_numerical.yml"));
  const Outcome r = listing(hm), mod = listing(moduleParameters()), tree = listing(treeNumerical());
  EXPECT_LT((r.q.segment(2, 6) - tree.q.segment(2, 6)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_TRUE(reproduces(r.tau_u[0], kPrintedForces[0]));
  EXPECT_TRUE(reproduces(r.tau_u[1], kPrintedForces[1]));
  EXPECT_LT((r.tau_u.tail(2) - mod.tau_u.tail(2)).cwiseAbs().maxCoeff(), 1e-8);
}
