#pragma once
/// @file hybrid_data.hpp
/// @brief The preallocated workspace of the hybrid algorithms (one per thread).

#include <Eigen/LU>
#include <memory>
#include <vector>

#include "spindle/hybrid/embedding_workspace.hpp"
#include "spindle/hybrid/hybrid_model.hpp"
#include "spindle/hybrid/projected_inertia_workspace.hpp"
#include "spindle/model/data.hpp"

namespace spindle {

struct ImplicitWorkspace;  // implicit_dynamics.hpp

/// Everything the hybrid algorithms compute. Sized once for a HybridModel; the algorithms write
/// here and allocate nothing.
struct HybridData {
  /// Sizes everything for `model` (the only allocation): y at model.neutralY(), q at the tree's
  /// neutral configuration, every module state at its reference, the rest zero. Use it with that
  /// model only.
  explicit HybridData(const HybridModel& model);

  Data tree;                         ///< workspace of the tree algorithms
  std::vector<ModuleState> modules;  ///< per-module closure state (warm starts, G_i, g_i, G_u,i)
  /// Per module: G_u,i⁻¹ (m_i×p_i), or the pseudo-inverse (G_uᵀG_u)⁻¹G_uᵀ for redundant actuation.
  std::vector<MatrixX> Gu_solve;
  ///@{
  std::vector<MatrixX> Gu_work, Gu_normal, Gu_normal_inv;  ///< workspaces of the inversion
  ///@}

  ///@{
  /// Independent coordinates y, ẏ, ÿ (sizes nqy, m, m) [rad, m and their rates]; a free flyer's
  /// block is (x, y, z, qx, qy, qz, qw) and its body twist (ω, v) in the root link's frame.
  VectorX y, yd, ydd;
  ///@}
  ///@{
  /// Spanning-tree coordinates q, q̇, q̈ (sizes nq, n, n) in HybridModel::tree's order.
  VectorX q, qd, qdd;
  ///@}
  ///@{
  /// Actuator coordinates u, u̇, ü (size p each): the values of the actuated joints [m or rad].
  VectorX u, ud, udd;
  ///@}
  VectorX tau;    ///< spanning-tree generalized forces (n) [N m, N]
  VectorX tau_y;  ///< independent-joint forces (m) [N m, N]
  VectorX tau_u;  ///< actuator forces (p) [N, N m]

  MatrixX Hy;         ///< Gᵀ M G (m×m)
  MatrixX Hu;         ///< actuation-space inertia (m×m; the free-flyer block stays in base coordinates)
  VectorX bias_y;     ///< Gᵀ (C q̇ + g_grav + M g) (m)
  MatrixX Hy_factor;  ///< Hy = L D Lᵀ: L below the diagonal, D⁻¹ on it (forward dynamics)
  VectorX rhs;        ///< m
  VectorX tmp_p;      ///< p
  ///@{
  MatrixX W1, W2;  ///< max(m, 6) × m workspaces for block solves
  ///@}
  /// Workspace of the implicit-constraint dynamics (implicit_dynamics.hpp), built by its first call.
  std::shared_ptr<ImplicitWorkspace> implicit;
  /// Nodes and workspace of the constraint-embedding forward dynamics (constraint_embedding.hpp).
  EmbeddingWorkspace embedding;
  /// Index maps and workspace of H_y = GᵀMG without the n×n M (forward dynamics, independentMassMatrix).
  ProjectedInertiaWorkspace projected;
};

}  // namespace spindle
