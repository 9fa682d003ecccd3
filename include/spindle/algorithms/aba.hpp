#pragma once
/// @file aba.hpp
/// @brief Forward dynamics by the articulated body algorithm, O(n).

#include "spindle/algorithms/rnea.hpp"

namespace spindle {

/// q̈ = M⁻¹(τ − C q̇ − g + Jᵀ W_ext) into data.ddq (returned) [rad/s², m/s²], M including
/// Model::armature: the inverse of rnea. q (nq), v (nv) [rad/s, m/s], tau (nv) [N m, N], f_ext as
/// for rnea (body frames, nbodies entries or nullptr); a free flyer's entries are body twist /
/// body wrench of the root link. Throws NumericalError naming the joint if an articulated
/// joint inertia is not positive (a massless subtree on a joint).
const VectorX& aba(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau,
                   const ExternalForces* f_ext = nullptr);

}  // namespace spindle
