#pragma once
// Fourth-order central differences: truncation O(h⁴), so h = 1e-4 leaves errors near 1e-12.

#include <functional>

#include "spindle/spatial/types.hpp"

namespace spindle::test {

inline constexpr double kFdStep = 1e-4;

/// d/ds f(s) at s = 0.
inline VectorX centralDifference(const std::function<VectorX(double)>& f, double h = kFdStep) {
  return (-f(2 * h) + 8.0 * f(h) - 8.0 * f(-h) + f(-2 * h)) / (12.0 * h);
}

}  // namespace spindle::test
