#pragma once
/// @file aba.hpp
/// @brief Forward dynamics by the articulated body algorithm, O(n).

#include "spindle/algorithms/rnea.hpp"

namespace spindle {

/// q̈ = M⁻¹(τ − C q̇ − g + Jᵀ W_ext) into data.ddq. Throws NumericalError if an articulated
/// joint inertia is not positive (a massless subtree on a joint).
const VectorX& aba(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau,
                   const ExternalForces* f_ext = nullptr);

}  // namespace spindle
