#pragma once
/// @file mass_matrix_and_rnea.hpp
/// @brief The mass matrix and one inverse dynamics from a single set of body placements.

#include "spindle/algorithms/rnea.hpp"

namespace spindle {

/// M(q) into data.M, as crba() computes it, and τ = rnea(q, v, a, f_ext) into data.tau, both from
/// one forward pass of placements: the Newton–Euler recursion runs in the world frame on the
/// composite-inertia pass's world inertias and subspaces, so that no body's velocity, acceleration
/// or wrench is carried through a joint placement. The direct forward dynamics needs both at the
/// same q (the bias is the RNEA at q̈ = the loops' acceleration bias); apart from the last bits
/// the results equal those of the two algorithms called one after the other. Units and free-flyer
/// conventions are those of crba() and rnea(). Updates data.X_parent, data.S, data.oMi, data.ov,
/// data.oa and data.of (not data.v, data.a_g, data.f).
void massMatrixAndRnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a,
                       const ExternalForces* f_ext = nullptr);

}  // namespace spindle
