#pragma once
// The forward map (u → y) of the 3-DOF orientational modules (internal header): damped Newton on
// their closed-form inverse kinematics, and every assembly mode by Newton from a seed grid over
// the 3-torus of joint angles. The 3-D counterparts of damped_newton.hpp.

#include "torus_roots3.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "spindle/spatial/types.hpp"

namespace spindle::detail {

/// `evaluate(y, u_out, A_out_or_null)` returns nullptr or why y is outside the workspace; A = ∂u/∂y.
/// Newton from y, halving steps that leave the workspace or do not reduce ‖u − IK(y)‖∞ (near the
/// workspace edge a full step can jump to where the IK has no solution). If y itself is outside,
/// `fallback` decides: restart from the reference y = 0 (the warm-started forward map) or fail
/// (a seed of the assembly-mode search). nullptr on convergence to `tolerance`, else the reason.
template <typename Evaluate>
const char* dampedNewton3(Evaluate&& evaluate, const Vector3& u, Vector3& y, int max_iterations, double tolerance,
                          bool fallback) {
  Vector3 uy;
  Vector3 u_try;
  Matrix3 A;
  if (evaluate(y, uy, &A)) {
    if (!fallback) return "the seed is outside the workspace";
    y.setZero();
    if (evaluate(y, uy, &A)) return "the reference configuration is outside the workspace";
  }
  double res = (u - uy).cwiseAbs().maxCoeff();
  for (int it = 0; it < max_iterations && res > tolerance; ++it) {
    const Eigen::PartialPivLU<Matrix3> lu(A);
    if (!(lu.rcond() > 1e-12)) return "the actuator Jacobian is singular (actuation singularity)";
    const Vector3 step = lu.solve(u - uy);
    bool accepted = false;
    for (double lambda = 1.0; lambda > 1e-3 && !accepted; lambda *= 0.5) {
      const Vector3 y_try = y + lambda * step;
      if (evaluate(y_try, u_try, nullptr)) continue;
      const double res_try = (u - u_try).cwiseAbs().maxCoeff();
      // Close to convergence rounding may stall the residual; take the full step there anyway.
      if (res_try < res || (lambda == 1.0 && res < 1e3 * tolerance)) {
        y = y_try;
        accepted = true;
      }
    }
    if (!accepted) return "Newton's method stalled (u is outside the workspace?)";
    evaluate(y, uy, &A);
    res = (u - uy).cwiseAbs().maxCoeff();
  }
  if (!(res <= tolerance)) return "Newton's method did not converge (u is outside the workspace?)";
  return nullptr;
}

/// Every assembly mode of a 3-DOF module: Newton from each seed of forEachTorusSeed3 over
/// (−π, π]³ (`solve_from(y)` runs Newton from y in place, nullptr on convergence), the roots wrapped
/// to (−π, π]. Two roots are one mode if `same(a, b)` (e.g. the same platform orientation reached
/// by the two Euler-angle solutions of a revolute chain); of those the one nearer y = 0 is kept.
/// Sorted by the distance from y = 0. Complete only if the grid is finer than every root's basin
/// of attraction inside the workspace: the count is the count of basins the seeds hit.
template <typename SolveFrom, typename Same>
std::vector<Vector3> modesFromSeedGrid3(SolveFrom&& solve_from, Same&& same, int n) {
  std::vector<Vector3> found;
  const auto wrap = [](double a) { return std::remainder(a, 2.0 * std::numbers::pi); };
  forEachTorusSeed3(n, [&](const Vector3& seed) {
    Vector3 y = seed;
    if (solve_from(y)) return;
    y = Vector3(wrap(y[0]), wrap(y[1]), wrap(y[2]));
    const auto known = std::find_if(found.begin(), found.end(), [&](const Vector3& f) { return same(f, y); });
    if (known == found.end()) {
      found.push_back(y);
    } else if (y.norm() < known->norm()) {
      *known = y;
    }
  });
  std::sort(found.begin(), found.end(), [](const Vector3& a, const Vector3& b) { return a.norm() < b.norm(); });
  return found;
}

}  // namespace spindle::detail
