#pragma once
/// @file hybrid_data.hpp
/// @brief The preallocated workspace of the hybrid algorithms (one per thread).

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <vector>

#include "spindle/hybrid/hybrid_model.hpp"
#include "spindle/model/data.hpp"

namespace spindle {

/// Everything the hybrid algorithms compute. Sized once for a HybridModel; the algorithms write
/// here and allocate nothing.
struct HybridData {
  explicit HybridData(const HybridModel& model);

  Data tree;                        ///< workspace of the tree algorithms
  std::vector<ModuleState> modules;  ///< per-module closure state (warm starts, G_i, g_i, G_u,i)
  /// Per module: G_u,i⁻¹ (m_i×p_i), or the pseudo-inverse (G_uᵀG_u)⁻¹G_uᵀ for redundant actuation.
  std::vector<MatrixX> Gu_solve;
  std::vector<MatrixX> Gu_work, Gu_normal, Gu_normal_inv;  ///< workspaces of the inversion

  VectorX y, yd, ydd;   ///< independent coordinates (nqy, m, m)
  VectorX q, qd, qdd;   ///< spanning tree (nq, n, n)
  VectorX u, ud, udd;   ///< actuators (p)
  VectorX tau;          ///< spanning-tree generalized forces (n)
  VectorX tau_y;        ///< independent-joint forces (m)
  VectorX tau_u;        ///< actuator forces (p) [N, N m]

  MatrixX Hy;   ///< Gᵀ M G (m×m)
  MatrixX Hu;   ///< actuation-space inertia (m×m; the free-flyer block stays in base coordinates)
  MatrixX MG;   ///< M G workspace (n×m)
  VectorX bias_y;  ///< Gᵀ (C q̇ + g_grav + M g) (m)
  Eigen::LLT<MatrixX> Hy_llt;
  VectorX rhs;  ///< m
  VectorX tmp_n;  ///< n
  VectorX tmp_p;  ///< p
  MatrixX W1, W2;  ///< max(m, 6) × m workspaces for block solves
};

}  // namespace spindle
