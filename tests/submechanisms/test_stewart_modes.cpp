// Every assembly mode of a Stewart–Gough platform by total-degree polynomial continuation
// (src/submechanisms/stewart_modes.hpp), checked against an independent multi-start Newton on the
// six leg equations in (rotation, position), the leg lengths, and the mirror symmetry of a planar
// base and platform; and, the other way round, the ACTIVE ANKLE's seed-grid enumeration against it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

#include "../../src/submechanisms/stewart_modes.hpp"
#include "spindle/submechanisms/active_ankle_kinematics.hpp"

using spindle::detail::StewartLegs;
using spindle::detail::StewartPose;

namespace {

constexpr double kPi = std::numbers::pi;

// Base and platform points on two circles (radii 0.5 m and 0.3 m), in pairs ±spread about
// 0°, 120°, 240° (base) and 60°, 180°, 300° (platform), both in their frames' z = 0 planes.
StewartLegs planarLegs(const StewartPose& pose, double spread_base, double spread_platform) {
  StewartLegs legs;
  for (int k = 0; k < 3; ++k) {
    for (int s = 0; s < 2; ++s) {
      const int i = 2 * k + s;
      const double sign = s == 0 ? -1.0 : 1.0;
      const double ab = 2.0 * kPi * k / 3.0 + sign * spread_base;
      const double ap = 2.0 * kPi * k / 3.0 + sign * (kPi / 3.0 - spread_platform);
      legs.a[i] = Eigen::Vector3d(0.5 * std::cos(ab), 0.5 * std::sin(ab), 0.0);
      legs.b[i] = Eigen::Vector3d(0.3 * std::cos(ap), 0.3 * std::sin(ap), 0.0);
      legs.length[i] = (pose.p + pose.R * legs.b[i] - legs.a[i]).norm();
    }
  }
  return legs;
}

double legError(const StewartLegs& legs, const StewartPose& P) {
  double e = 0.0;
  for (int i = 0; i < 6; ++i) e = std::max(e, std::abs((P.p + P.R * legs.b[i] - legs.a[i]).norm() - legs.length[i]));
  return e;
}

bool contains(const std::vector<StewartPose>& set, const StewartPose& P, double tol) {
  return std::any_of(set.begin(), set.end(), [&](const StewartPose& o) {
    return (o.R - P.R).cwiseAbs().maxCoeff() < tol && (o.p - P.p).cwiseAbs().maxCoeff() < tol;
  });
}

// Newton on the six leg equations in (ω, ṗ) from a seed, the rotation updated on SO(3).
bool newton(const StewartLegs& legs, StewartPose& P) {
  for (int it = 0; it < 60; ++it) {
    Eigen::Matrix<double, 6, 1> f;
    Eigen::Matrix<double, 6, 6> J;
    for (int i = 0; i < 6; ++i) {
      const Eigen::Vector3d Rb = P.R * legs.b[i];
      const Eigen::Vector3d d = P.p + Rb - legs.a[i];
      f[i] = 0.5 * (d.squaredNorm() - legs.length[i] * legs.length[i]);
      J.block<1, 3>(i, 0) = Rb.cross(d).transpose();
      J.block<1, 3>(i, 3) = d.transpose();
    }
    if (f.cwiseAbs().maxCoeff() < 1e-15) return true;
    Eigen::Matrix<double, 6, 1> step = -J.fullPivLu().solve(f);
    if (!step.allFinite()) return false;
    if (step.norm() > 0.5) step *= 0.5 / step.norm();
    const double angle = step.head<3>().norm();
    if (angle > 0.0) P.R = Eigen::AngleAxisd(angle, step.head<3>() / angle).toRotationMatrix() * P.R;
    P.p += step.tail<3>();
  }
  return false;
}

}  // namespace

TEST(StewartModes, ContinuationFindsEveryAssembly) {
  StewartPose physical;
  physical.R = (Eigen::AngleAxisd(0.1, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  physical.p = Eigen::Vector3d(0.02, -0.03, 0.45);
  const StewartLegs legs = planarLegs(physical, 0.2, 0.25);
  const auto t0 = std::chrono::steady_clock::now();
  int tracked = 0;
  const std::vector<StewartPose> modes = spindle::detail::stewartAssemblies(legs, {0.6, 0.8}, &tracked);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[ stewart ] %zu real assemblies, %d of 4096 paths finite, %.2f s\n", modes.size(), tracked, s);
  EXPECT_TRUE(contains(modes, physical, 1e-10));
  double e = 0.0;
  for (const StewartPose& P : modes) e = std::max(e, legError(legs, P));
  EXPECT_LT(e, 1e-12);
  // Mirror pairs through the base plane z = 0: R' = M R M, p' = M p (both planes through z = 0).
  const Eigen::Matrix3d M = Eigen::Vector3d(1, 1, -1).asDiagonal();
  for (const StewartPose& P : modes) {
    StewartPose Q;
    Q.R = M * P.R * M;
    Q.p = M * P.p;
    EXPECT_TRUE(contains(modes, Q, 1e-9));
  }
  // Independent: multi-start Newton.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int found = 0;
  int missed = 0;
  for (int it = 0; it < 3000; ++it) {
    StewartPose P;
    P.R = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    P.p = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.8;
    if (!newton(legs, P)) continue;
    ++found;
    if (!contains(modes, P, 1e-7)) ++missed;
  }
  EXPECT_EQ(missed, 0);
  std::printf("[ stewart ] multi-start Newton: %d converged, %d not in the continuation set\n", found, missed);
}

// The ACTIVE ANKLE's rod equations are a Stewart–Gough forward kinematics between the crank points
// (fixed for given cranks) and the EE points: the continuation checks the completeness of its
// seed-grid enumeration (active_ankle::forwardKinematicsAll).
TEST(StewartModes, ActiveAnkleSeedGridFindsEveryContinuationRoot) {
  const spindle::ActiveAnkleGeometry g = spindle::ActiveAnkleGeometry::book(0.035, 0.035, 0.1);
  const spindle::Vector3 u = spindle::Vector3(5, 10, 15) * kPi / 180.0;
  const std::array<spindle::Vector3, 6> c = spindle::active_ankle::crankPoints(g, u);
  StewartLegs legs;
  for (int i = 0; i < 6; ++i) {
    legs.a[i] = c[i];
    legs.b[i] = g.ee_point[i];
    legs.length[i] = g.rod_length[i];
  }
  const std::vector<StewartPose> roots = spindle::detail::stewartAssemblies(legs, {0.6, 0.8});
  const std::vector<spindle::AnklePose> grid = spindle::active_ankle::forwardKinematicsAll(g, u, spindle::AnklePose());
  EXPECT_EQ(roots.size(), grid.size());
  for (const spindle::AnklePose& p : grid) {
    StewartPose P;
    P.R = p.R;
    P.p = p.e;
    EXPECT_TRUE(contains(roots, P, 1e-9));
  }
  std::printf("[ stewart ] ACTIVE ANKLE at (5, 10, 15) deg: %zu roots by continuation, %zu by the 12^3 seed grid\n",
              roots.size(), grid.size());
}
