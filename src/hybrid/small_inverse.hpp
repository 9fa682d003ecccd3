#pragma once
// Inverse of the small square matrices of one module (G_u,i is 1×1 to 6×6), in preallocated
// storage: Eigen's decompositions allocate in compute() and rcond(), which the hot paths may not.

#include <algorithm>
#include <cmath>

#include "spindle/spatial/types.hpp"

namespace spindle::detail {

/// The closed forms of invertSmall for 1×1 and 2×2 matrices.
template <typename MA, typename MI>
double invert1x1(const MA& A, MI& inv) {
  const double a = A(0, 0);
  inv(0, 0) = 1.0 / a;
  return std::abs(a) > 0.0 && std::isfinite(inv(0, 0)) ? 1.0 : 0.0;
}

template <typename MA, typename MI>
double invert2x2(const MA& A, MI& inv) {
  const double a = A(0, 0);
  const double b = A(0, 1);
  const double c = A(1, 0);
  const double d = A(1, 1);
  const double det = a * d - b * c;
  if (!(std::abs(det) > 0.0)) return 0.0;
  const double s = 1.0 / det;
  inv(0, 0) = d * s;
  inv(0, 1) = -b * s;
  inv(1, 0) = -c * s;
  inv(1, 1) = a * s;
  const double na = std::max(std::abs(a) + std::abs(c), std::abs(b) + std::abs(d));
  const double ni = std::max(std::abs(d) + std::abs(c), std::abs(b) + std::abs(a)) * std::abs(s);
  return (na > 0.0 && ni > 0.0 && std::isfinite(ni)) ? 1.0 / (na * ni) : 0.0;
}

/// inv = A⁻¹ by Gauss–Jordan elimination with partial pivoting; `work` must have A's size and is
/// overwritten. Returns the reciprocal 1-norm condition number 1/(‖A‖₁‖A⁻¹‖₁), 0 if A is singular.
template <typename MA, typename MI, typename MW>
double invertSmall(const MA& A, MI& inv, MW& work) {
  const int n = static_cast<int>(A.rows());
  // The 1×1 and 2×2 G_u of the lambda modules and the ankles in closed form (the elimination's
  // loops and row swaps cost several times the arithmetic there). Same condition number.
  if (n == 1) return invert1x1(A, inv);
  if (n == 2) return invert2x2(A, inv);
  work = A;
  inv.setIdentity();
  for (int c = 0; c < n; ++c) {
    int piv = c;
    for (int r = c + 1; r < n; ++r) {
      if (std::abs(work(r, c)) > std::abs(work(piv, c))) piv = r;
    }
    const double d = work(piv, c);
    if (!(std::abs(d) > 0.0)) return 0.0;
    if (piv != c) {
      work.row(piv).swap(work.row(c));
      inv.row(piv).swap(inv.row(c));
    }
    work.row(c) /= d;
    inv.row(c) /= d;
    for (int r = 0; r < n; ++r) {
      if (r == c) continue;
      const double f = work(r, c);
      if (f == 0.0) continue;
      work.row(r) -= f * work.row(c);
      inv.row(r) -= f * inv.row(c);
    }
  }
  const double na = A.cwiseAbs().colwise().sum().maxCoeff();
  const double ni = inv.cwiseAbs().colwise().sum().maxCoeff();
  return (na > 0.0 && ni > 0.0 && std::isfinite(ni)) ? 1.0 / (na * ni) : 0.0;
}

}  // namespace spindle::detail
