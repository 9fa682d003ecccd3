#pragma once
// The forward map (u → y) of the 2-DOF orientational modules (internal header): Newton on their
// closed-form inverse kinematics, halving steps that leave the workspace or do not reduce the
// residual — near the workspace edge a full step can jump to where the IK has no solution.

#include <Eigen/LU>
#include <cmath>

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

}  // namespace spindle::detail
