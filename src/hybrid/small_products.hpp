#pragma once
// Products with the small blocks of one module (G_i is n_i×m_i with m_i ≤ 6, typically 1 or 2
// columns). Eigen's dynamic-size GEMV and GEMM kernels are built for large matrices: on these
// blocks their dispatch and packing cost more than the arithmetic (perf: a fifth of the RH5 leg's
// inverse dynamics went to the block products and the G_u inversions around one RNEA). Plain
// loops are exact in the same way (one rounding per multiply-add).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "spindle/spatial/types.hpp"

namespace spindle::detail {

/// out = A x (out has A.rows() entries, x A.cols()). Row by row, each sum in a register:
/// accumulating column by column into `out` makes every entry a chain of stores and reloads,
/// since the compiler cannot prove that out does not alias A or x.
template <typename X, typename Out>
inline void multiplySmall(const MatrixX& A, const X& x, Out&& out) {
  const Eigen::Index rows = A.rows();
  const Eigen::Index cols = A.cols();
  // One and two columns (serial joints, lambdas, ankles) without the inner loop.
  if (cols == 1) {
    const double x0 = x[0];
    for (Eigen::Index r = 0; r < rows; ++r) {
      out[r] = A(r, 0) * x0;
    }
    return;
  }
  if (cols == 2) {
    const double x0 = x[0];
    const double x1 = x[1];
    for (Eigen::Index r = 0; r < rows; ++r) {
      out[r] = A(r, 0) * x0 + A(r, 1) * x1;
    }
    return;
  }
  for (Eigen::Index r = 0; r < rows; ++r) {
    double sum = 0.0;
    for (Eigen::Index c = 0; c < cols; ++c) {
      sum += A(r, c) * x[c];
    }
    out[r] = sum;
  }
}

/// out = Aᵀ x (out has A.cols() entries, x A.rows()).
template <typename X, typename Out>
inline void multiplyTransposedSmall(const MatrixX& A, const X& x, Out&& out) {
  for (Eigen::Index c = 0; c < A.cols(); ++c) {
    double sum = 0.0;
    for (Eigen::Index r = 0; r < A.rows(); ++r) {
      sum += A(r, c) * x[r];
    }
    out[c] = sum;
  }
}

/// Largest column sum of |A| (the matrix 1-norm); NaN if A holds one.
inline double oneNormSmall(const MatrixX& A) {
  double norm = 0.0;
  for (Eigen::Index c = 0; c < A.cols(); ++c) {
    double sum = 0.0;
    for (Eigen::Index r = 0; r < A.rows(); ++r) {
      sum += std::abs(A(r, c));
    }
    norm = sum > norm || std::isnan(sum) ? sum : norm;
  }
  return norm;
}

/// Largest |A(r, c)|; NaN if A holds one. Four running maxima: one chain of compare-and-select
/// costs its latency per entry.
inline double maxAbsSmall(const MatrixX& A) {
  std::array<double, 4> m{0.0, 0.0, 0.0, 0.0};
  bool nan = false;
  const Eigen::Index size = A.size();
  Eigen::Index k = 0;
  for (; k + 4 <= size; k += 4) {
    for (int j = 0; j < 4; ++j) {
      const double v = std::abs(A(k + j));
      nan |= std::isnan(v);
      m[j] = std::max(m[j], v);
    }
  }
  for (; k < size; ++k) {
    const double v = std::abs(A(k));
    nan |= std::isnan(v);
    m[0] = std::max(m[0], v);
  }
  return nan ? std::numeric_limits<double>::quiet_NaN() : std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
}

}  // namespace spindle::detail
