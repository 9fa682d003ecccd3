#pragma once
// Every assembly mode of six legs of given lengths between base points a_i and platform points b_i
// (the forward kinematics of a Stewart–Gough platform, internal header) by polynomial continuation.
//
// Unknowns x = (p / L, R column-major): the platform origin p scaled by the length L and the nine
// entries of its rotation. Equations, 12 quadratics: the legs (‖p + R b_i − a_i‖² − ℓ_i²) / L² = 0
// and the orthogonality c_jᵀ c_k − δ_jk = 0 (c_j the columns of R). Total degree 2¹² = 4096: the
// homotopy H(x, t) = (1 − t) γ G(x) + t F(x) from the start system G_j = x_j² − 1 (roots ±1), γ a
// fixed random complex number (the gamma trick: for all but finitely many γ every isolated root of
// F is the end of some path, and no path meets a singularity for t < 1). Each path is tracked in
// complex arithmetic (RK4 predictor, Newton corrector, adaptive step, a step rejected whose
// correction is large); paths whose norm exceeds kDiverged go to infinity and are dropped.
// Endpoints with an imaginary part below kReal are polished by real Newton on F; those with
// det R = −1 (the mirror images, RᵀR = I has both components) are no assemblies and dropped.
//
// Completeness is that of path tracking: a path that jumps to another path loses a root. The
// callers check it against multi-start Newton.

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <vector>

namespace spindle::detail {

/// The legs of a Stewart–Gough forward kinematics problem (base frame, SI units).
struct StewartLegs {
  std::array<Eigen::Vector3d, 6> a;  ///< leg ends on the base [m]
  std::array<Eigen::Vector3d, 6> b;  ///< leg ends on the platform, in the platform frame [m]
  std::array<double, 6> length{};    ///< leg lengths ‖p + R b_i − a_i‖ [m]
};

/// One assembly: platform rotation R and origin p (base frame).
struct StewartPose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< platform orientation
  Eigen::Vector3d p = Eigen::Vector3d::Zero();      ///< platform origin [m]
};

namespace stewart_modes {

using Complex = std::complex<double>;
template <typename S>
using Vec12 = Eigen::Matrix<S, 12, 1>;
template <typename S>
using Mat12 = Eigen::Matrix<S, 12, 12>;

// A path whose |x| exceeds kDiverged is taken to go to infinity. Real roots have |x| < 5 (|R_jk| ≤ 1,
// |p| ≤ 3 L); a path to one that wandered beyond 2000 times that would be lost.
inline constexpr double kDiverged = 1e4;
inline constexpr int kEndgameSteps = 12;  // Newton on F at t = 1, to rounding
inline constexpr double kReal = 1e-7;     // imaginary part of a real endpoint, relative to |x|

/// The rotation block of x (entries 3..11, column-major).
template <typename S>
Eigen::Matrix<S, 3, 3> rotationOf(const Vec12<S>& x) {
  Eigen::Matrix<S, 3, 3> R;
  for (int c = 0; c < 3; ++c) R.col(c) = x.template segment<3>(3 + 3 * c);
  return R;
}

/// F(x) and its Jacobian for the scaled unknowns (in real or complex arithmetic).
template <typename S>
void system(const StewartLegs& legs, double L, const Vec12<S>& x, Vec12<S>& f, Mat12<S>* J) {
  using V3 = Eigen::Matrix<S, 3, 1>;
  const V3 p = x.template head<3>() * L;
  const Eigen::Matrix<S, 3, 3> R = rotationOf(x);
  if (J) J->setZero();
  for (int i = 0; i < 6; ++i) {
    const V3 d = p + R * legs.b[i].template cast<S>() - legs.a[i].template cast<S>();
    // dᵀd, not d.dot(d), which conjugates d in complex arithmetic.
    f[i] = (d.transpose() * d)(0, 0) / (L * L) - legs.length[i] * legs.length[i] / (L * L);
    if (J) {
      for (int r = 0; r < 3; ++r) {
        (*J)(i, r) = S(2.0) * d[r] / L;
        for (int c = 0; c < 3; ++c) (*J)(i, 3 + 3 * c + r) = S(2.0) * d[r] * legs.b[i][c] / (L * L);
      }
    }
  }
  constexpr std::array<std::array<int, 2>, 6> kPairs = {{{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}};
  for (int e = 0; e < 6; ++e) {
    const int j = kPairs[e][0];
    const int k = kPairs[e][1];
    f[6 + e] = (R.col(j).transpose() * R.col(k))(0, 0) - S(j == k ? 1.0 : 0.0);
    if (J) {
      for (int r = 0; r < 3; ++r) {
        (*J)(6 + e, 3 + 3 * j + r) += R(r, k);
        (*J)(6 + e, 3 + 3 * k + r) += R(r, j);
      }
    }
  }
}

/// The homotopy H(x, t), ∂H/∂x and ∂H/∂t.
inline void homotopy(const StewartLegs& legs, double L, Complex gamma, const Vec12<Complex>& x, double t,
                     Vec12<Complex>& h, Mat12<Complex>& Hx, Vec12<Complex>& Ht) {
  Vec12<Complex> f;
  Mat12<Complex> J;
  system<Complex>(legs, L, x, f, &J);
  const Vec12<Complex> g = x.cwiseProduct(x) - Vec12<Complex>::Ones();
  h = (1.0 - t) * gamma * g + t * f;
  Hx = t * J;
  for (int j = 0; j < 12; ++j) Hx(j, j) += (1.0 - t) * gamma * 2.0 * x[j];
  Ht = f - gamma * g;
}

/// dx/dt = −H_x⁻¹ H_t at (x, t); false at a singular H_x.
inline bool tangent(const StewartLegs& legs, double L, Complex gamma, const Vec12<Complex>& x, double t,
                    Vec12<Complex>& dx) {
  Vec12<Complex> h;
  Vec12<Complex> Ht;
  Mat12<Complex> Hx;
  homotopy(legs, L, gamma, x, t, h, Hx, Ht);
  const Eigen::PartialPivLU<Mat12<Complex>> lu(Hx);
  dx = -lu.solve(Ht);
  return dx.allFinite();
}

/// One RK4 prediction from (x, t) to t + dt and up to three Newton corrections there; false if
/// the corrector does not converge or corrects by much (it may have jumped to another path).
inline bool step(const StewartLegs& legs, double L, Complex gamma, const Vec12<Complex>& x, double t, double dt,
                 Vec12<Complex>& y) {
  constexpr int kCorrections = 3;
  Vec12<Complex> k1;
  Vec12<Complex> k2;
  Vec12<Complex> k3;
  Vec12<Complex> k4;
  const double t1 = t + dt;
  if (!(tangent(legs, L, gamma, x, t, k1) && tangent(legs, L, gamma, x + 0.5 * dt * k1, t + 0.5 * dt, k2) &&
        tangent(legs, L, gamma, x + 0.5 * dt * k2, t + 0.5 * dt, k3) && tangent(legs, L, gamma, x + dt * k3, t1, k4))) {
    return false;
  }
  const Vec12<Complex> predicted = x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  y = predicted;
  Vec12<Complex> hv;
  Vec12<Complex> Ht;
  Mat12<Complex> Hx;
  for (int it = 0; it < kCorrections; ++it) {
    homotopy(legs, L, gamma, y, t1, hv, Hx, Ht);
    const Vec12<Complex> dy = Eigen::PartialPivLU<Mat12<Complex>>(Hx).solve(hv);
    if (!dy.allFinite()) return false;
    y -= dy;
    if (dy.norm() < 1e-9 * (1.0 + y.norm())) return (y - predicted).norm() <= 1e-3 * (1.0 + y.norm());
  }
  return false;
}

/// Tracks one path from t = 0 to 1; false if it diverges or the step collapses.
inline bool track(const StewartLegs& legs, double L, Complex gamma, Vec12<Complex>& x) {
  double t = 0.0;
  double h = 0.02;
  constexpr double kMaxStep = 0.25;
  constexpr double kMinStep = 1e-12;
  Vec12<Complex> y;
  while (t < 1.0) {
    const double dt = std::min(h, 1.0 - t);
    if (step(legs, L, gamma, x, t, dt, y)) {
      x = y;
      t += dt;
      h = std::min(kMaxStep, 2.0 * h);
      if (x.norm() > kDiverged) return false;
    } else {
      h *= 0.5;
      if (h < kMinStep) return false;
    }
  }
  // Newton on F at t = 1 to rounding; singular endpoints (at infinity) do not converge.
  Vec12<Complex> f;
  Mat12<Complex> J;
  for (int it = 0; it < kEndgameSteps; ++it) {
    system<Complex>(legs, L, x, f, &J);
    const Vec12<Complex> step = Eigen::PartialPivLU<Mat12<Complex>>(J).solve(f);
    if (!step.allFinite()) return false;
    x -= step;
    if (step.norm() < 1e-12 * (1.0 + x.norm())) return x.norm() < kDiverged;
  }
  return false;
}

/// Real Newton on F from x (in place); false unless it converges.
inline bool polish(const StewartLegs& legs, double L, Vec12<double>& x) {
  Vec12<double> f;
  Mat12<double> J;
  for (int it = 0; it < 20; ++it) {
    system<double>(legs, L, x, f, &J);
    if (f.cwiseAbs().maxCoeff() < 1e-15) return true;
    const Vec12<double> step = Eigen::PartialPivLU<Mat12<double>>(J).solve(f);
    if (!step.allFinite()) return false;
    x -= step;
  }
  system<double>(legs, L, x, f, nullptr);
  return f.cwiseAbs().maxCoeff() < 1e-13;
}

}  // namespace stewart_modes

/// Every real assembly (det R = +1) of the legs, each polished to rounding and listed once (poses
/// within 1e-8 merged). `gamma` is the homotopy's random constant, `paths_tracked` (if given) the
/// number of paths that reached t = 1. Takes seconds: 4096 paths.
inline std::vector<StewartPose> stewartAssemblies(const StewartLegs& legs, std::complex<double> gamma,
                                                  int* paths_tracked = nullptr) {
  namespace sm = stewart_modes;
  double L = 0.0;
  for (int i = 0; i < 6; ++i) L = std::max({L, legs.length[i], legs.a[i].norm(), legs.b[i].norm()});
  std::vector<StewartPose> out;
  int tracked = 0;
  for (int path = 0; path < 4096; ++path) {
    sm::Vec12<sm::Complex> x;
    for (int j = 0; j < 12; ++j) x[j] = ((path >> j) & 1) != 0 ? -1.0 : 1.0;
    if (!sm::track(legs, L, gamma, x)) continue;
    ++tracked;
    if (x.imag().norm() > sm::kReal * (1.0 + x.norm())) continue;
    sm::Vec12<double> xr = x.real();
    if (!sm::polish(legs, L, xr)) continue;
    StewartPose P;
    P.p = xr.head<3>() * L;
    P.R = sm::rotationOf(xr);
    if (P.R.determinant() < 0.0) continue;
    const bool known = std::any_of(out.begin(), out.end(), [&](const StewartPose& o) {
      return (o.R - P.R).cwiseAbs().maxCoeff() < 1e-8 && (o.p - P.p).cwiseAbs().maxCoeff() < 1e-8 * L;
    });
    if (!known) out.push_back(P);
  }
  if (paths_tracked) *paths_tracked = tracked;
  return out;
}

}  // namespace spindle::detail
