// The plain-loop Cholesky of the direct forward dynamics against Eigen's LLT, and its rejection of
// matrices that are not positive definite (forward dynamics turns that into a NumericalError).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <limits>
#include <random>

#include "../../src/hybrid/small_cholesky.hpp"
#include "test_models.hpp"

using namespace spindle;

namespace {

MatrixX randomSpd(int n, std::mt19937& rng) {
  const MatrixX B = MatrixX::NullaryExpr(n, n, [&] { return std::uniform_real_distribution<double>(-1.0, 1.0)(rng); });
  return B * B.transpose() + 0.1 * MatrixX::Identity(n, n);
}

}  // namespace

TEST(SmallCholesky, FactorAndSolveEqualEigensLlt) {
  std::mt19937 rng(7);
  for (int n = 1; n <= 14; ++n) {
    const MatrixX A = randomSpd(n, rng);
    MatrixX L = MatrixX::Constant(n, n, std::numeric_limits<double>::quiet_NaN());
    ASSERT_TRUE(detail::choleskyFactor(A, L)) << n;
    const Eigen::LLT<MatrixX> llt(A);
    const MatrixX L_ref = llt.matrixL();
    EXPECT_LT(test::relErr(MatrixX(L.triangularView<Eigen::Lower>()), L_ref), 1e-13) << n;
    const VectorX b = test::randomVector(n, rng);
    VectorX x = b;
    detail::choleskySolveInPlace(L, x);
    EXPECT_LT(test::relErr(A * x, b), 1e-12) << n;
    EXPECT_LT(test::relErr(x, llt.solve(b)), 1e-10) << n;
  }
}

TEST(SmallCholesky, RejectsIndefiniteSemidefiniteAndNan) {
  std::mt19937 rng(8);
  MatrixX A = randomSpd(6, rng);
  MatrixX L(6, 6);
  MatrixX indefinite = A;
  indefinite(3, 3) = -1.0;
  EXPECT_FALSE(detail::choleskyFactor(indefinite, L));
  EXPECT_FALSE(detail::choleskyFactor(MatrixX::Zero(6, 6), L));
  A(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(detail::choleskyFactor(A, L));
}
