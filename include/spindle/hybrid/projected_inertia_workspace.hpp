#pragma once
/// @file projected_inertia_workspace.hpp
/// @brief The index lists and preallocated workspace of the one-pass H_y = GᵀMG (held by
/// HybridData), which projects the composite-inertia columns onto G without forming M.

#include <vector>

#include "spindle/spatial/types.hpp"

namespace spindle {

struct HybridModel;

/// Built once from a HybridModel; the algorithms write into it without allocating. Coordinates
/// are tree velocity indices.
struct ProjectedInertiaWorkspace {
  ///@{
  /// Per coordinate: its module, its index within the module, and its slot among the module's exits.
  std::vector<int> module_of_v, local_of_v, exit_slot_of_v;
  ///@}
  std::vector<char> serial;  ///< per module: γ is the identity (G = I)
  ///@{
  /// The pairs (r, a), r ≤ a, of coordinates of one module with r's body on the root path of a's
  /// (M(r, a) ≠ 0 only for those), module after module; module i's run from index pair_begin[i]
  /// up to, not including, pair_begin[i + 1].
  std::vector<int> pair_r, pair_a, pair_begin;
  ///@}
  ///@{
  /// The exits of a module are the distinct bodies outside it that its bodies hang from (one for
  /// a single-handled module). The coordinates on the root path of exit e (e = exit_begin[i] + slot
  /// for module i) are the entries of path_v from index path_begin[e] up to, not including,
  /// path_begin[e + 1].
  std::vector<int> exit_begin, path_begin, path_v;
  ///@}
  std::vector<Vector6> F;       ///< per coordinate: composite inertia of its subtree times S, world frame
  std::vector<Vector6> F_exit;  ///< per (exit slot, column) of the current module: Σ G(a, k) F_a

  /// Sizes everything for `model` and derives the lists.
  void build(const HybridModel& model);
};

}  // namespace spindle
