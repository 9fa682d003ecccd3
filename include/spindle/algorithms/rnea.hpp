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
/// external wrench that pushes the robot reduces the torque the joints must supply), with
/// Model::armature · q̈ added. q (nq), v = q̇ (nv) [rad/s, m/s], a = q̈ (nv) [rad/s², m/s²]; a free
/// flyer's v and a are its body twist and its time derivative in the root link's frame. f_ext:
/// nbodies entries or nullptr. Returns data.tau [N m, N] (free flyer: the body wrench (n, f) on the
/// root link). Updates data.X_parent, data.v, data.a_g and data.f, not data.oMi.
const VectorX& rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a,
                    const ExternalForces* f_ext = nullptr);

/// C(q, q̇) q̇ + g(q) [N m, N] into data.nle (returned): rnea with q̈ = 0 and no external wrench.
const VectorX& nonLinearEffects(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);

/// g(q) [N m, N] into data.g (returned): rnea with q̇ = q̈ = 0, with Model::gravity (world frame).
const VectorX& generalizedGravity(const Model& model, Data& data, ConstVectorRef q);

}  // namespace spindle
