// SE(3), twists, wrenches and their maps checked against their matrix definitions (book §6.2):
// exp/log against the 4×4 matrix exponential, Ad against T[V]T⁻¹, ad against the commutator.
#include <gtest/gtest.h>

#include <random>
#include <unsupported/Eigen/MatrixFunctions>

#include "spindle/spatial/se3.hpp"

using namespace spindle;

namespace {

Eigen::Matrix4d hat(const Motion& V) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m.topLeftCorner<3, 3>() = skew(V.w);
  m.topRightCorner<3, 1>() = V.v;
  return m;
}

Motion vee(const Eigen::Matrix4d& m) { return {unskew(m.topLeftCorner<3, 3>()), m.topRightCorner<3, 1>()}; }

struct Rng {
  std::mt19937 gen{42};
  Vector3 vec(double s = 1.0) {
    std::uniform_real_distribution<double> d(-s, s);
    return {d(gen), d(gen), d(gen)};
  }
  Motion twist(double s = 1.0) { return {vec(s), vec(s)}; }
  SE3 pose() { return expSE3(twist(2.0)); }
};

}  // namespace

TEST(SE3, ExpMatchesMatrixExponential) {
  Rng r;
  for (int k = 0; k < 200; ++k) {
    const Motion V = r.twist(k < 20 ? 1e-6 : 2.5);
    const Eigen::Matrix4d E = hat(V).exp();
    EXPECT_LT((expSE3(V).matrix() - E).norm(), 1e-12);
  }
}

TEST(SE3, LogInvertsExpIncludingNearPi) {
  Rng r;
  for (int k = 0; k < 300; ++k) {
    Motion V = r.twist(1.0);
    if (k % 3 == 1) V.w = V.w.normalized() * (M_PI - 1e-7);  // close to the cut locus
    if (k % 3 == 2) V.w *= 1e-9;
    const SE3 T = expSE3(V);
    const Motion L = logSE3(T);
    EXPECT_TRUE(expSE3(L).isApprox(T, 1e-9)) << "k=" << k;
  }
  // Exactly π: the log has norm π and reproduces R.
  const Matrix3 R = Eigen::AngleAxisd(M_PI, Vector3(1, 2, 3).normalized()).toRotationMatrix();
  const Vector3 w = logSO3(R);
  EXPECT_NEAR(w.norm(), M_PI, 1e-12);
  EXPECT_LT((expSO3(w) - R).norm(), 1e-12);
}

TEST(SE3, CompositionInverseAndPointAction) {
  Rng r;
  const SE3 A = r.pose(), B = r.pose();
  EXPECT_LT(((A * B).matrix() - A.matrix() * B.matrix()).norm(), 1e-13);
  EXPECT_LT(((A.inverse()).matrix() - A.matrix().inverse()).norm(), 1e-12);
  const Vector3 x = r.vec();
  EXPECT_LT((A.act(x) - (A.matrix() * x.homogeneous()).head<3>()).norm(), 1e-13);
}

TEST(SE3, AdjointIsConjugationOfTwistMatrix) {
  Rng r;
  for (int k = 0; k < 50; ++k) {
    const SE3 T = r.pose();
    const Motion V = r.twist();
    const Motion expected = vee(T.matrix() * hat(V) * T.matrix().inverse());
    EXPECT_LT((T.act(V).toVector() - expected.toVector()).norm(), 1e-12);
    EXPECT_LT((T.adjoint() * V.toVector() - expected.toVector()).norm(), 1e-12);
    EXPECT_LT((T.actInv(T.act(V)).toVector() - V.toVector()).norm(), 1e-12);
  }
}

TEST(SE3, WrenchMapsAreDualToTwistMaps) {
  // Power is frame independent: (Ad_T⁻ᵀ W)·(Ad_T V) = W·V.
  Rng r;
  for (int k = 0; k < 50; ++k) {
    const SE3 T = r.pose();
    const Motion V = r.twist();
    const Force W(r.vec(), r.vec());
    EXPECT_NEAR(T.act(W).dot(T.act(V)), W.dot(V), 1e-12);
    EXPECT_NEAR(T.actInv(W).dot(T.actInv(V)), W.dot(V), 1e-12);
    const Vector6 expected = T.adjoint().inverse().transpose() * W.toVector();
    EXPECT_LT((T.act(W).toVector() - expected).norm(), 1e-12);
  }
}

TEST(SE3, AdIsTheLieBracket) {
  Rng r;
  for (int k = 0; k < 50; ++k) {
    const Motion A = r.twist(), B = r.twist();
    const Motion bracket = vee(hat(A) * hat(B) - hat(B) * hat(A));
    EXPECT_LT((A.cross(B).toVector() - bracket.toVector()).norm(), 1e-13);
    EXPECT_LT((adMatrix(A) * B.toVector() - bracket.toVector()).norm(), 1e-13);
    // ad* = −adᵀ.
    const Force W(r.vec(), r.vec());
    EXPECT_LT((crossDual(A, W).toVector() + adMatrix(A).transpose() * W.toVector()).norm(), 1e-13);
  }
}

TEST(SE3, AdjointOfExpIsExpOfAd) {
  // Ad_{exp([V])} = exp(ad_V): ties the two maps together.
  Rng r;
  const Motion V = r.twist();
  const Matrix6 lhs = expSE3(V).adjoint();
  const Matrix6 rhs = adMatrix(V).exp();
  EXPECT_LT((lhs - rhs).norm(), 1e-11);
}

TEST(SE3, RollPitchYawFollowsUrdf) {
  // URDF: R = Rz(yaw) Ry(pitch) Rx(roll); a pure yaw of 90° maps x to y.
  const Matrix3 R = rotationFromRPY(0, 0, M_PI / 2);
  EXPECT_LT((R * Vector3::UnitX() - Vector3::UnitY()).norm(), 1e-15);
  const Matrix3 R2 = rotationFromRPY(0.3, -0.2, 0.7);
  const Matrix3 expected =
      expSO3(Vector3::UnitZ() * 0.7) * expSO3(Vector3::UnitY() * -0.2) * expSO3(Vector3::UnitX() * 0.3);
  EXPECT_LT((R2 - expected).norm(), 1e-14);
}
