#pragma once
// H_y = Gᵀ M G straight from the composite-inertia columns, without the spanning tree's n×n M.
//
// In the world frame M(r, a) = S_rᵀ F_a with F_a = I_c(a) S_a (I_c(a) the composite inertia of
// the subtree of coordinate a's body) whenever r's body is on the root path of a's, and zero
// otherwise. Within a module that is a small local block. Between a module C and an earlier module
// R only the coordinates of R on the root path of C's handle (its exit body) meet C, and there
// Σ_a G(a, k) F_a, one wrench per column k of C, stands for all of C: the off-diagonal blocks of
// H_y cost a dot product per (ancestor coordinate, column) instead of a column of M per tree
// coordinate and two products with G.

#include "spindle/algorithms/rnea.hpp"
#include "spindle/hybrid/hybrid_data.hpp"

namespace spindle::detail {

/// H_y into data.Hy (both triangles) at data.q, and τ = RNEA(q, q̇, q̈, f_ext) of the spanning tree
/// into data.tree.tau at data.q, data.qd, data.qdd, from one set of placements. The modules' G
/// must be those at data.q.
void projectedMassMatrixAndRnea(const HybridModel& model, HybridData& data, const ExternalForces* f_ext);

/// H_y alone into data.Hy at data.q.
void projectedMassMatrix(const HybridModel& model, HybridData& data);

}  // namespace spindle::detail
