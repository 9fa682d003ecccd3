#pragma once
// Factorisation H_y = L D Lᵀ and solve of the independent-joint mass matrix (m×m, m = 6 for one
// RH5 leg) in preallocated storage. Eigen's dynamic LLT spends more on its blocking and dispatch
// than on the arithmetic at these sizes; and without the square roots of a Cholesky factor, and
// with D⁻¹ kept for the solve, the factor's chain of dependent operations has one division per
// column and none in the solve (at m = 6 that chain, not the arithmetic, is the cost).

#include "spindle/spatial/types.hpp"

namespace spindle::detail {

/// A = L D Lᵀ from the lower triangle of the symmetric A into F: L's strictly lower part (its
/// diagonal is 1) in F's strictly lower triangle, D⁻¹ on F's diagonal, and L(i, j) D_j at F(j, i)
/// (the products every later column needs). False if A is not positive definite (a pivot ≤ 0 or
/// NaN); F is then incomplete.
inline bool ldltFactor(const MatrixX& A, MatrixX& F) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    double d = A(j, j);
    for (Eigen::Index k = 0; k < j; ++k) d -= F(j, k) * F(k, j);
    if (!(d > 0.0)) return false;
    const double inv = 1.0 / d;
    F(j, j) = inv;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = A(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= F(i, k) * F(k, j);
      F(j, i) = s;
      F(i, j) = s * inv;
    }
  }
  return true;
}

/// x ← (L D Lᵀ)⁻¹ x from ldltFactor's F: forward substitution with L, D⁻¹, back substitution with Lᵀ.
inline void ldltSolveInPlace(const MatrixX& F, VectorX& x) {
  const Eigen::Index n = F.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    double s = x[i];
    for (Eigen::Index k = 0; k < i; ++k) s -= F(i, k) * x[k];
    x[i] = s;
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    double s = x[i] * F(i, i);
    for (Eigen::Index k = i + 1; k < n; ++k) s -= F(k, i) * x[k];
    x[i] = s;
  }
}

}  // namespace spindle::detail
