// Spatial inertia against its definition: M_b = Ad⁻ᵀ M_c Ad⁻¹ (book eq. 6.54), change of frame,
// momentum and kinetic energy.
#include <gtest/gtest.h>

#include <random>

#include "spindle/spatial/inertia.hpp"

using namespace spindle;

namespace {
Matrix6 comFrameInertia(double m, const Matrix3& Ic) {
  Matrix6 M = Matrix6::Zero();
  M.topLeftCorner<3, 3>() = Ic;
  M.bottomRightCorner<3, 3>() = m * Matrix3::Identity();
  return M;
}
Matrix3 randomInertia(std::mt19937& g) {
  std::uniform_real_distribution<double> d(0.1, 1.0);
  const Matrix3 R = expSO3(Vector3(d(g), -d(g), d(g)));
  const Vector3 l(d(g), d(g), d(g));
  return R * l.asDiagonal() * R.transpose();
}
}  // namespace

TEST(Inertia, ParallelAxisMatchesAdjointTransform) {
  std::mt19937 g(7);
  for (int k = 0; k < 20; ++k) {
    const double m = 0.5 + k;
    const Matrix3 Ic = randomInertia(g);
    const Vector3 c(0.1 * k, -0.2, 0.3);
    const Inertia I = Inertia::fromMassComInertia(m, c, Ic);
    // The COM frame sits at c with axes parallel to b: ᵇT_c = (1, c).
    const SE3 bTc(Matrix3::Identity(), c);
    const Matrix6 Ainv = bTc.adjoint().inverse();
    const Matrix6 expected = Ainv.transpose() * comFrameInertia(m, Ic) * Ainv;
    EXPECT_LT((I.matrix() - expected).norm(), 1e-12);
    EXPECT_LT((I.com() - c).norm(), 1e-14);
    EXPECT_LT((I.inertiaCom() - Ic).norm(), 1e-12);
  }
}

TEST(Inertia, TransformedByMatchesAdjointTransform) {
  std::mt19937 g(9);
  for (int k = 0; k < 20; ++k) {
    const Inertia I = Inertia::fromMassComInertia(1.0 + k, Vector3(0.2, 0.1 * k, -0.3), randomInertia(g));
    const SE3 aTb = expSE3(Motion(Vector3(0.3, -0.5, 0.2 * k), Vector3(1.0, -2.0, 0.5)));
    const Matrix6 Ainv = aTb.adjoint().inverse();
    const Matrix6 expected = Ainv.transpose() * I.matrix() * Ainv;
    EXPECT_LT((I.transformedBy(aTb).matrix() - expected).norm(), 1e-11);
  }
}

TEST(Inertia, MassLessBodyStaysExact) {
  const Inertia I(0.0, Vector3::Zero(), Matrix3::Identity() * 1e-3);
  const Inertia J = I.transformedBy(SE3(expSO3(Vector3(0.1, 0.2, 0.3)), Vector3(1, 2, 3)));
  EXPECT_EQ(J.mass(), 0.0);
  EXPECT_LT((J.inertiaOrigin().trace() - 3e-3), 1e-15);
  EXPECT_TRUE(J.firstMoment().isZero(0.0));
}

TEST(Inertia, MomentumAndKineticEnergy) {
  std::mt19937 g(3);
  const Inertia I = Inertia::fromMassComInertia(2.5, Vector3(0.1, -0.2, 0.05), randomInertia(g));
  const Motion V(Vector3(0.3, -0.1, 0.7), Vector3(1.0, 0.5, -0.2));
  EXPECT_LT(((I * V).toVector() - I.matrix() * V.toVector()).norm(), 1e-13);
  // ½ m |v_c|² + ½ ωᵀ I_c ω, with v_c the velocity of the centre of mass.
  const Vector3 vc = V.v + V.w.cross(I.com());
  const double T = 0.5 * I.mass() * vc.squaredNorm() + 0.5 * V.w.dot(I.inertiaCom() * V.w);
  EXPECT_NEAR(I.kineticEnergy(V), T, 1e-13);
  EXPECT_TRUE((I.matrix() - I.matrix().transpose()).isZero(1e-15));
}

TEST(Inertia, SumIsSumOfMatrices) {
  std::mt19937 g(5);
  const Inertia A = Inertia::fromMassComInertia(1.0, Vector3(0.1, 0, 0), randomInertia(g));
  const Inertia B = Inertia::fromMassComInertia(2.0, Vector3(0, 0.3, 0), randomInertia(g));
  EXPECT_LT(((A + B).matrix() - (A.matrix() + B.matrix())).norm(), 1e-14);
}
