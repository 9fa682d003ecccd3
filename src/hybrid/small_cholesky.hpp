#pragma once
// Cholesky factorisation and solve of the independent-joint mass matrix H_y (m×m, m = 6 for one
// RH5 leg) in preallocated storage. Eigen's dynamic LLT spends more on its blocking and dispatch
// than on the arithmetic at these sizes (perf: 6 % of the leg's direct forward dynamics).

#include <cmath>

#include "spindle/spatial/types.hpp"

namespace spindle::detail {

/// L with A = L Lᵀ into the lower triangle of `L` (its upper triangle is left as it was), reading
/// only the lower triangle of the symmetric A. False if A is not positive definite (a pivot ≤ 0 or
/// NaN); L is then incomplete.
inline bool choleskyFactor(const MatrixX& A, MatrixX& L) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    double d = A(j, j);
    for (Eigen::Index k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    if (!(d > 0.0)) return false;
    const double ljj = std::sqrt(d);
    L(j, j) = ljj;
    const double inv = 1.0 / ljj;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = A(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s * inv;
    }
  }
  return true;
}

/// x ← (L Lᵀ)⁻¹ x: forward substitution with L, then back substitution with Lᵀ.
inline void choleskySolveInPlace(const MatrixX& L, VectorX& x) {
  const Eigen::Index n = L.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    double s = x[i];
    for (Eigen::Index k = 0; k < i; ++k) s -= L(i, k) * x[k];
    x[i] = s / L(i, i);
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    double s = x[i];
    for (Eigen::Index k = i + 1; k < n; ++k) s -= L(k, i) * x[k];
    x[i] = s / L(i, i);
  }
}

}  // namespace spindle::detail
