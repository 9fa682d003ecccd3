#pragma once
/// @file rnea.hpp
/// @brief Inverse dynamics by the recursive Newton–Euler algorithm (book §6.4, body-fixed form).

#include <vector>

#include "spindle/algorithms/configuration.hpp"
#include "spindle/model/data.hpp"

namespace spindle {

/// External wrenches, one per body (index 0 unused), each acting on body i and expressed in the
/// frame of body i (moment about its origin) [N m, N]. Pass nullptr for none.
using ExternalForces = std::vector<Force>;

/// τ = M(q) q̈ + C(q, q̇) q̇ + g(q) − Σ Jᵢᵀ W_ext,i (book eq. 6.62 with τ_ext = −Jᵀ W_ext: an
/// external wrench that pushes the robot reduces the torque the joints must supply).
/// Returns data.tau.
const VectorX& rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a,
                    const ExternalForces* f_ext = nullptr);

/// C(q, q̇) q̇ + g(q) into data.nle.
const VectorX& nonLinearEffects(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);

/// g(q) into data.g.
const VectorX& generalizedGravity(const Model& model, Data& data, ConstVectorRef q);

}  // namespace spindle
