#pragma once
/// @file embedding_workspace.hpp
/// @brief The node structure and preallocated workspace of the constraint-embedding forward
/// dynamics (book §8.4), held by HybridData.

#include <string>
#include <vector>

#include "spindle/spatial/se3.hpp"

namespace spindle {

struct HybridModel;

/// One node of the articulated-body recursion over the module tree: a parallel module whose
/// bodies move together as one node parameterised by its independent velocities (book §8.4.1),
/// or one joint of a serial module (an ordinary ABA step).
struct EmbeddingNode {
  int module = 0;         ///< index in HybridModel::modules
  int first_body = 0;     ///< the node's tree bodies are first_body .. first_body + bodies − 1
  int bodies = 1;         ///< number of tree bodies in the node
  int handle = 0;         ///< the body outside the node it hangs from (book: p; 0 = world)
  int m = 0;              ///< velocity coordinates of the node (ẏ entries)
  int yd = 0;             ///< offset of those coordinates in ẏ
  bool embedded = false;  ///< a parallel module node; otherwise one tree joint
  int factor = -1;        ///< index into EmbeddingWorkspace::L / K of an embedded node
};

/// Built once from a HybridModel; the algorithms write into it without allocating.
struct EmbeddingWorkspace {
  std::vector<EmbeddingNode> nodes;  ///< in tree order: every node after the node of its handle
  /// Why this model cannot be run by constraint embedding (empty if it can): a parallel module
  /// whose bodies hang from more than one body outside it has no single handle.
  std::string unsupported;

  // Per tree body of an embedded node (unused entries for the bodies of serial nodes).
  std::vector<int> body_col;  ///< first of the body's m columns in J and F
  std::vector<SE3> T;         ///< ᵖT_b: pose of body b in its node's handle frame
  std::vector<Motion> c;      ///< body acceleration for a_p = 0, ÿ = 0 (the book's c'_G)
  Matrix6X J;                 ///< ∂a_b/∂ÿ in body b (the rows of the book's J_G = A_G X_G G_G)
  Matrix6X F;                 ///< I_bᴬ J_b

  // Per embedded node.
  std::vector<MatrixX> L;  ///< lower Cholesky factor of D = J_Gᵀ I_Gᴬ J_G + Gᵀ diag(armature) G
  std::vector<MatrixX> K;  ///< L⁻¹ U_Aᵀ (m×6), U_A = A(p,G)ᵀ I_Gᴬ J_G: the node's inertia coupling seen at p

  VectorX z;  ///< L⁻¹ u per node (ẏ layout)
  ///@{
  VectorX tau_y, w;  ///< m-vectors: the applied independent forces, a scratch vector
  ///@}
  VectorX yd_zero;  ///< m zeros
  Matrix6X UA;      ///< 6 × (largest node m) scratch

  /// Sizes everything for `model` and derives the nodes.
  void build(const HybridModel& model);
};

}  // namespace spindle
