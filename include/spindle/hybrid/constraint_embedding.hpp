#pragma once
/// @file constraint_embedding.hpp
/// @brief O(n) forward dynamics of series-parallel hybrid robots by constraint embedding (book §8.4):
/// every parallel module is one node of an articulated-body recursion over the module tree.

#include "spindle/hybrid/algorithms.hpp"

namespace spindle {

/// Forward dynamics by constraint embedding; same semantics and units as forwardDynamics.
/// Result in data.ydd (and data.qdd, data.udd). Throws NumericalError naming the module whose
/// articulated inertia is singular.
void forwardDynamicsEmbedding(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                              ConstVectorRef tau_u, const ExternalForces* f_ext = nullptr);

/// Constraint-embedding forward dynamics from independent-joint forces τ_y (m entries); same
/// semantics as forwardDynamicsIndependent.
void forwardDynamicsEmbeddingIndependent(const HybridModel& model, HybridData& data, ConstVectorRef y,
                                         ConstVectorRef yd, ConstVectorRef tau_y,
                                         const ExternalForces* f_ext = nullptr);

/// out = H_y⁻¹ v with H_y = GᵀMG (eq. 8.26): the recursion's factorisation (the node inertias D,
/// U_A) applied to v, at ẏ = 0 and without gravity; H_y is never formed. Closes the loops at y
/// (data.q, data.modules, as independentMassMatrix does); the solution is also left in data.ydd.
void applyInverseIndependentMassMatrix(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef v,
                                       Eigen::Ref<VectorX> out);

/// out = H_u⁻¹ v with H_u = Tᵀ H_y T (see actuationMassMatrix): H_u⁻¹ = T⁻¹ H_y⁻¹ T⁻ᵀ.
/// Throws NumericalError for a redundantly actuated module (T not invertible).
void applyInverseActuationMassMatrix(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef v,
                                     Eigen::Ref<VectorX> out);

}  // namespace spindle
