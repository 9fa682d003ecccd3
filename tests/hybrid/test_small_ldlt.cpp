// The plain-loop L D Lᵀ of the direct forward dynamics against Eigen's LLT (without pivoting,
// L_ldlt = L_llt diag(L_llt)⁻¹ and D = diag(L_llt)²), and its rejection of matrices that are not
// positive definite (forward dynamics turns that into a NumericalError).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <limits>
#include <random>

#include "../../src/hybrid/small_ldlt.hpp"
#include "test_models.hpp"

using namespace spindle;

namespace {

MatrixX randomSpd(int n, std::mt19937& rng) {
  const MatrixX B = MatrixX::NullaryExpr(n, n, [&] { return std::uniform_real_distribution<double>(-1.0, 1.0)(rng); });
  return B * B.transpose() + 0.1 * MatrixX::Identity(n, n);
}

}  // namespace

TEST(SmallLdlt, FactorAndSolveEqualEigensLlt) {
  std::mt19937 rng(7);
  for (int n = 1; n <= 14; ++n) {
    const MatrixX A = randomSpd(n, rng);
    MatrixX F = MatrixX::Constant(n, n, std::numeric_limits<double>::quiet_NaN());
    ASSERT_TRUE(detail::ldltFactor(A, F)) << n;
    const Eigen::LLT<MatrixX> llt(A);
    const MatrixX C = llt.matrixL();
    const VectorX c = C.diagonal();
    MatrixX L = F.triangularView<Eigen::StrictlyLower>();
    L.diagonal().setOnes();
    EXPECT_LT(test::relErr(L, MatrixX(C * c.cwiseInverse().asDiagonal())), 1e-13) << n;
    EXPECT_LT(test::relErr(VectorX(F.diagonal().cwiseInverse()), VectorX(c.cwiseAbs2())), 1e-13) << n;
    const VectorX b = test::randomVector(n, rng);
    VectorX x = b;
    detail::ldltSolveInPlace(F, x);
    EXPECT_LT(test::relErr(A * x, b), 1e-12) << n;
    EXPECT_LT(test::relErr(x, llt.solve(b)), 1e-10) << n;
  }
}

TEST(SmallLdlt, RejectsIndefiniteSemidefiniteAndNan) {
  std::mt19937 rng(8);
  MatrixX A = randomSpd(6, rng);
  MatrixX F(6, 6);
  MatrixX indefinite = A;
  indefinite(3, 3) = -1.0;
  EXPECT_FALSE(detail::ldltFactor(indefinite, F));
  EXPECT_FALSE(detail::ldltFactor(MatrixX::Zero(6, 6), F));
  A(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(detail::ldltFactor(A, F));
}
