#pragma once
// Every root of a forward map with three angular unknowns by multi-start Newton (internal header),
// for modules whose forward kinematics has no polynomial elimination in the book (the ACTIVE ANKLE),
// and the seed grid itself, which the 3-RUS's assembly-mode search (newton3.hpp) shares.
//
// Completeness rests on the seeding alone: a root is found only if some seed of the grid lies in
// its basin of attraction, and nothing bounds the basins' size. The callers check it empirically
// (the same roots at two grid densities, and against polynomial continuation where one exists).

#include <Eigen/Core>
#include <algorithm>
#include <numbers>
#include <vector>

namespace spindle::detail {

/// Calls `visit(angles)` for the n³ cell centres `angles` of a regular grid on (−π, π]³ (n at
/// least 2), the last angle fastest: the seeds of every multi-start search over the 3-torus.
template <typename Visit>
void forEachTorusSeed3(int n, Visit&& visit) {
  n = std::max(n, 2);
  constexpr double pi = std::numbers::pi;
  const double step = 2.0 * pi / n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        visit(Eigen::Vector3d(-pi + (i + 0.5) * step, -pi + (j + 0.5) * step, -pi + (k + 0.5) * step));
      }
    }
  }
}

/// Calls `from_seed(angles, emit)` for the seeds of forEachTorusSeed3; `from_seed` runs Newton
/// from the seed(s) it derives from the angles and calls `emit(root)` for each converged root.
/// Roots that `same(a, b)` identifies with an earlier one are dropped; the rest are returned in
/// the order found.
template <typename Root, typename FromSeed, typename Same>
std::vector<Root> rootsOnTorus3(FromSeed&& from_seed, Same&& same, int n) {
  std::vector<Root> found;
  const auto emit = [&](const Root& r) {
    if (std::none_of(found.begin(), found.end(), [&](const Root& f) { return same(f, r); })) found.push_back(r);
  };
  forEachTorusSeed3(n, [&](const Eigen::Vector3d& angles) { from_seed(angles, emit); });
  return found;
}

}  // namespace spindle::detail
