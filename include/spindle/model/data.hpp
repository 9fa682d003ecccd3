#pragma once
/// @file data.hpp
/// @brief The preallocated workspace of the tree algorithms (one per thread).

#include <vector>

#include "spindle/model/model.hpp"

namespace spindle {

/// Everything the tree algorithms compute, sized once for a Model. Algorithms write here and
/// allocate nothing. Per-body quantities are indexed by body; body 0 is the world.
/// Naming: `X_parent[i]` = ᵖT_i (body i in its parent), `oMi[i]` = ⁰T_i (body i in the world).
/// Twists `v[i]` and accelerations `a[i]` are body-fixed (in the frame of body i); `a[i]` is the
/// classical time derivative of the body twist, ∂V_i/∂t, not including gravity.
struct Data {
  /// Sizes every entry for `model` (nbodies, nv, frames) and zeroes the outputs; the only
  /// allocation. The Data may only be used with that model.
  explicit Data(const Model& model);

  std::vector<SE3> X_parent;  ///< ᵖT_i(q)
  std::vector<SE3> oMi;       ///< ⁰T_i(q)
  std::vector<double> sin_q;  ///< sin q_i of each revolute joint i (set with X_parent)
  std::vector<double> cos_q;  ///< cos q_i of each revolute joint i
  std::vector<Motion> v;      ///< body twist of body i [rad/s, m/s]
  std::vector<Motion> a;      ///< body acceleration (without gravity) [rad/s², m/s²]
  std::vector<Motion> a_g;    ///< body acceleration with the gravity offset (RNEA), in body i
  std::vector<Force> f;       ///< wrench transmitted by joint i, in body i [N m, N]
  std::vector<SE3> oMf;       ///< ⁰T_f of each Model::frames entry
  std::vector<Motion> S;      ///< motion subspace of 1-DOF joint i in body i
  std::vector<Motion> c;      ///< velocity product term ad_{v_i} S_i q̇_i (bias acceleration), in body i

  VectorX tau;  ///< generalized forces (RNEA output) [N m, N]
  MatrixX M;    ///< joint-space inertia matrix (CRBA output; full symmetric) [kg m², kg m, kg]
  VectorX nle;  ///< nonlinear effects C(q,q̇)q̇ + g(q) [N m, N]
  VectorX g;    ///< generalized gravity g(q) [N m, N]
  VectorX ddq;  ///< ABA output q̈ [rad/s², m/s²] (free flyer: body-twist derivative)

  // CRBA workspace
  std::vector<Inertia> Ycrb;     ///< composite rigid-body inertia of the subtree of body i, in the world frame
  std::vector<Vector6> S_world;  ///< motion-subspace column of each velocity coordinate in the world frame, (ω, v)
  std::vector<Motion> ov;        ///< massMatrixAndRnea(): twist of body i in the world frame
  std::vector<Motion> oa;        ///< massMatrixAndRnea(): acceleration of body i with the gravity offset, world frame
  std::vector<Force> of;         ///< massMatrixAndRnea(): wrench transmitted by joint i, world frame

  // ABA workspace. The tree ABA works in the world frame; the constraint-embedding ABA
  // (hybrid/constraint_embedding.hpp) uses IA, pA, D_inv, u and Dinv_ff in body frames.
  std::vector<Matrix6> IA;       ///< articulated-body inertia of body i (world frame in aba())
  std::vector<Vector6> pA;       ///< articulated bias force of body i (world frame in aba())
  std::vector<Vector6> v_world;  ///< aba(): spatial velocity of body i in the world frame, (ω, v)
  std::vector<Vector6> c_world;  ///< aba(): velocity-product acceleration of body i, world frame
  std::vector<Vector6> a_world;  ///< aba(): spatial acceleration of body i incl. gravity, world frame
  Matrix6X U;                    ///< IA S, one column per velocity coordinate
  VectorX D_inv;                 ///< (Sᵀ IA S)⁻¹ for 1-DOF joints
  VectorX u;                     ///< τ − Sᵀ pA
  std::vector<Matrix6> Dinv_ff;  ///< (Sᵀ IA S)⁻¹ of free-flyer joints (6×6)

  // Centre of mass
  Vector3 com = Vector3::Zero();                  ///< centre of mass in the world [m]
  Vector3 vcom = Vector3::Zero();                 ///< its velocity in the world [m/s]
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jcom;  ///< ∂com/∂v (3×nv): ċom = Jcom v [m/s]
  std::vector<Vector3> subtree_h;    ///< first moment of mass of subtree i about the world origin, world frame [kg m]
  std::vector<double> subtree_mass;  ///< mass of the subtree rooted at body i [kg]

  // Jacobian workspace
  Matrix6X J;  ///< a frame Jacobian
};

}  // namespace spindle
