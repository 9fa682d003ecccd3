#pragma once
// The world-frame Newton–Euler pass of massMatrixAndRnea(), for the hybrid layer's one-pass
// H_y = GᵀMG and bias, which shares its placements but not the tree's column sweep.

#include "spindle/algorithms/rnea.hpp"

namespace spindle::detail {

/// placeBodies() (world placements, world inertias in data.Ycrb, world subspaces), then
/// τ = rnea(q, v, a, f_ext) into data.tau by the world-frame recursion. data.Ycrb holds each
/// body's own inertia afterwards, ready for a composite sweep.
void placeAndWorldRnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a,
                       const ExternalForces* f_ext);

}  // namespace spindle::detail
