#pragma once
// The forward map (u → y) of the 2-DOF orientational modules (internal header): Newton on their
// closed-form inverse kinematics, halving steps that leave the workspace or do not reduce the
// residual — near the workspace edge a full step can jump to where the IK has no solution.

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace spindle::detail {

/// `evaluate(y, u_out, A_out_or_null)` returns nullptr or why y is outside the workspace; A = ∂u/∂y.
/// Starts from y (falling back to the reference y = 0 if y itself is outside) and returns nullptr on
/// convergence to ‖u − IK(y)‖∞ ≤ tolerance, or the reason it failed.
template <typename Evaluate>
const char* dampedNewton2(Evaluate&& evaluate, const Eigen::Vector2d& u, Eigen::Vector2d& y, int max_iterations,
                          double tolerance, double singular_tolerance) {
  Eigen::Vector2d uy;
  Eigen::Vector2d u_try;
  Eigen::Matrix2d A;
  // A warm start outside the workspace (a state never closed) falls back to the reference pose.
  if (evaluate(y, uy, &A)) {
    y.setZero();
    if (evaluate(y, uy, &A)) return "the reference configuration is outside the workspace";
  }
  double res = (u - uy).cwiseAbs().maxCoeff();
  for (int it = 0; it < max_iterations && res > tolerance; ++it) {
    const Eigen::PartialPivLU<Eigen::Matrix2d> lu(A);
    if (!(std::abs(lu.determinant()) > singular_tolerance * A.squaredNorm())) {
      return "the actuator Jacobian is singular (actuation singularity)";
    }
    const Eigen::Vector2d step = lu.solve(u - uy);
    bool accepted = false;
    for (double lambda = 1.0; lambda > 1e-3 && !accepted; lambda *= 0.5) {
      const Eigen::Vector2d y_try = y + lambda * step;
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

/// Every assembly mode of a 2-DOF module: Newton from each point of an n × n grid of seeds over the
/// torus (−π, π]² (`solve_from(y)` runs Newton from y in place and returns nullptr on
/// convergence), the roots wrapped to (−π, π], duplicates (within 1e-8 rad) merged, sorted by their
/// distance from y = 0. A grid finer than the roots' basins finds them all; the 2-SPRR+1U ankle's
/// Table 4.2 is reproduced exactly with n = 48.
template <typename SolveFrom>
std::vector<Eigen::Vector2d> rootsOnTorus(SolveFrom&& solve_from, int n) {
  std::vector<Eigen::Vector2d> found;
  n = std::max(n, 2);
  constexpr double pi = std::numbers::pi;
  const double step = 2.0 * pi / n;
  const auto wrap = [&](double a) { return std::remainder(a, 2.0 * pi); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      Eigen::Vector2d y(-pi + (i + 0.5) * step, -pi + (j + 0.5) * step);
      if (solve_from(y)) continue;
      y = Eigen::Vector2d(wrap(y[0]), wrap(y[1]));
      const bool known = std::any_of(found.begin(), found.end(), [&](const Eigen::Vector2d& f) {
        return std::max(std::abs(wrap(f[0] - y[0])), std::abs(wrap(f[1] - y[1]))) < 1e-8;
      });
      if (!known) found.push_back(y);
    }
  }
  std::sort(found.begin(), found.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.norm() < b.norm(); });
  return found;
}

}  // namespace spindle::detail
