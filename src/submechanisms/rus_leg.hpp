#pragma once
// The R-U-S leg of the 3-RUS and 6-RUS modules (internal header): its closed-form inverse
// kinematics for a platform pose, the leg's rows of q, G and g, reading the legs from the URDF and
// the NUMERICAL fallback. The solver is inline because it is the modules' hot path.

#include "module_geometry.hpp"
#include "stewart_common.hpp"

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <span>
#include <string>

#include "spindle/model/model.hpp"
#include "spindle/submechanisms/rus_leg.hpp"
#include "spindle/submechanisms/submechanism.hpp"

namespace spindle::detail {

/// Below this [× length scale] a distance of an R-U-S leg has collapsed: singular configuration
/// or workspace edge.
inline constexpr double kRusCollapseTolerance = 1e-9;

/// One leg for a platform pose (base frame).
struct RusLegState {
  Vector3 k;  // rod end = platform point
  Vector3 c;  // crank end (U centre)
  double th = 0.0, u1 = 0.0, u2 = 0.0;
  Vector3 w0, w1, w2;  // crank and U axes
  Matrix3 Jinv;        // of J = [w0 × (k − a), w1 × (k − c), w2 × (k − c)]
};

inline double wrapAngle(double x) {
  constexpr double kPi = std::numbers::pi;
  if (x > kPi) return x - 2.0 * kPi;
  if (x <= -kPi) return x + 2.0 * kPi;
  return x;
}

/// The leg for the platform pose T; nullptr, or why the pose is outside the workspace.
inline const char* solveRusLeg(const RusLeg& leg, const SE3& T, double length_scale, bool enforce_limits,
                               RusLegState& l) {
  const double tiny = kRusCollapseTolerance * length_scale;
  l.k = T.act(leg.p);
  // The crank end c(θ) on the sphere ‖k − c‖ = L about the platform point, in the crank joint
  // frame: P cos θ + Q sin θ = R.
  const Vector3 d = leg.R0.transpose() * (l.k - leg.a);
  const Vector3& c0 = leg.X1.p;
  const Vector3 c_par = leg.a0.dot(c0) * leg.a0;
  const Vector3 c_perp = c0 - c_par;
  const double Pc = d.dot(c_perp);
  const double Qc = d.dot(leg.a0.cross(c_perp));
  const double Rc = 0.5 * (d.squaredNorm() + c0.squaredNorm() - leg.o.squaredNorm()) - d.dot(c_par);
  const double rho = std::hypot(Pc, Qc);
  if (!(rho > tiny * tiny)) return "the platform point is on the crank axis";
  const double ratio = Rc / rho;
  if (!(std::abs(ratio) <= 1.0)) return "the rod cannot reach the platform point from the crank";
  l.th = wrapAngle(std::atan2(Qc, Pc) + leg.crank_branch * std::acos(ratio));
  const Matrix3 R_c = leg.R0 * rotation(leg.a0, l.th);
  l.w0 = leg.R0 * leg.a0;
  l.c = leg.a + R_c * c0;
  const Matrix3 R1 = R_c * leg.X1.R;
  const Vector3 rod = l.k - l.c;
  const Vector3 a2 = leg.R12 * leg.a2;
  if (!pointAlong(leg.a1, a2, leg.R12 * leg.o, R1.transpose() * rod, leg.u_branch, l.u1, l.u2)) {
    return "the U joint cannot point the rod at the platform point";
  }
  l.w1 = R1 * leg.a1;
  l.w2 = R1 * rotation(leg.a1, l.u1) * a2;
  Matrix3 J;
  J << l.w0.cross(l.k - leg.a), l.w1.cross(rod), l.w2.cross(rod);
  const double det = J.determinant();
  if (!(std::abs(det) > kRusCollapseTolerance * length_scale * length_scale * length_scale)) {
    return "the leg is singular (crank and rod aligned, or the rod along its first U axis)";
  }
  l.Jinv = J.inverse();
  if (enforce_limits) {
    if (!withinLimits(leg.lim0, l.th)) return "the crank angle would leave its joint limits";
    if (!withinLimits(leg.lim1, l.u1) || !withinLimits(leg.lim2, l.u2)) return "a U angle would leave its joint limits";
  }
  return nullptr;
}

/// The crank angles u (and A = ∂u/∂y if not null) of every leg for the platform pose T with the
/// chain's unit twists S (chain order); nullptr, or why the pose is outside the workspace (and
/// the leg in *bad_leg, if not null).
template <std::size_t NLegs, typename Chain, typename Twists, typename VectorU, typename MatrixA>
const char* rusActuators(const std::array<RusLeg, NLegs>& legs, const Chain& chain, const SE3& T, const Twists& S,
                         double length_scale, bool enforce_limits, VectorU& u, MatrixA* A, int* bad_leg) {
  for (std::size_t i = 0; i < NLegs; ++i) {
    RusLegState l;
    if (const char* why = solveRusLeg(legs[i], T, length_scale, enforce_limits, l)) {
      if (bad_leg) *bad_leg = static_cast<int>(i);
      return why;
    }
    const auto row = static_cast<Eigen::Index>(i);
    u[row] = l.th;
    if (!A) continue;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      (*A)(row, chain[k].yi) = l.Jinv.row(0).dot(pointVelocity(S[k], l.k));
    }
  }
  return nullptr;
}

/// The leg's rows of q, G and g: the leg joints' angles, their velocities per unit ẏ (S_y: the
/// chain's twists in y order) and their accelerations at ÿ = 0 for the platform twist V_P and
/// acceleration A_P. Always inlined into closeAt, the hot path: as a call (GCC does not inline it
/// by itself) the closures measured some 5 % slower.
template <std::size_t NY, typename VectorQ, typename MatrixG>
[[gnu::always_inline]] inline void rusLegClosure(const RusLeg& leg, const RusLegState& l,
                                                 const std::array<Motion, NY>& S_y, const Motion& V_P,
                                                 const Motion& A_P, VectorQ& q, MatrixG& G, VectorQ& g) {
  q[leg.iR] = l.th;
  q[leg.iU1] = l.u1;
  q[leg.iU2] = l.u2;
  for (std::size_t j = 0; j < NY; ++j) {
    const Vector3 x = l.Jinv * pointVelocity(S_y[j], l.k);
    const auto col = static_cast<Eigen::Index>(j);
    G(leg.iR, col) = x[0];
    G(leg.iU1, col) = x[1];
    G(leg.iU2, col) = x[2];
  }
  // g: k̈ of the rod end (J ẍ + bias) equals the platform point's acceleration at ÿ = 0.
  const Vector3 v_k = pointVelocity(V_P, l.k);
  const Vector3 x = l.Jinv * v_k;
  const Motion xi0 = revoluteTwist(l.w0, leg.a);
  const Motion xi1 = revoluteTwist(l.w1, l.c);
  const Motion xi2 = revoluteTwist(l.w2, l.c);
  const Motion V1 = x[0] * xi0;
  const Motion V2 = V1 + x[1] * xi1;
  const Motion V_R = V2 + x[2] * xi2;
  const Motion bias = x[1] * V1.cross(xi1) + x[2] * V2.cross(xi2);
  const Vector3 acc = l.Jinv * (pointAcceleration(A_P, V_P, l.k) - pointVelocity(bias, l.k) - V_R.w.cross(v_k));
  g[leg.iR] = acc[0];
  g[leg.iU1] = acc[1];
  g[leg.iU2] = acc[2];
}

/// Throws the module's error for a reason (never returns).
using RusFail = std::function<void(const std::string&)>;

/// Reads the legs R_i-U_i1-U_i2 that hang from the base link besides the chain's first joint
/// `first`, leg i being the one of spec.active[i]; returns the length scale (the longest leg at
/// q = 0). `bad` throws for a tree that is no R-U-S module, `misfit` for geometry outside the
/// closed form; `chain_name` names the chain in messages ("central joint", "platform chain").
double readRusLegs(const Model& model, const ModuleSpec& spec, int base, int first, int platform,
                   std::span<RusLeg> legs, const std::string& chain_name, const RusFail& bad, const RusFail& misfit);

/// The module as NUMERICAL: the rod end of leg i is the link fixed to U_i2 (R_i → U_i1 → U_i2).
SubmechanismPtr numericalRus(const ModuleSpec& spec, const std::string& source_file, const std::string& why);

}  // namespace spindle::detail
