#pragma once
/// @file forward_dynamics.hpp
/// @brief Forward dynamics of hybrid robots by a method chosen at run time: the direct method
/// (eq. 7.36, algorithms.hpp), constraint embedding (constraint_embedding.hpp) or implicit
/// constraints (eq. 7.30, implicit_dynamics.hpp). All three give the same ÿ, q̈, ü.

#include <string>
#include <vector>

#include "spindle/hybrid/algorithms.hpp"

namespace spindle {

/// How forward dynamics computes ÿ. All give the same result to rounding (tests/hybrid); they
/// differ in cost and in what they are independent of (the implicit method uses cut-joint
/// constraints instead of the modules' explicit closures).
enum class ForwardDynamicsMethod {
  Automatic,  ///< the fastest for the model (automaticForwardDynamicsMethod)
  Direct,     ///< ÿ = (GᵀMG)⁻¹ (...), eq. 7.36: O(n m + m³)
  Embedding,  ///< articulated-body recursion over the module tree: O(n)
  Implicit,   ///< spanning tree plus cut-joint constraints, eq. 7.30: the generic baseline
};

/// "auto", "direct", "embedding", "implicit".
std::string forwardDynamicsMethodName(ForwardDynamicsMethod method);
/// The names above, in that order.
const std::vector<std::string>& forwardDynamicsMethodNames();
/// The method of a name; throws Error listing the valid names for any other.
ForwardDynamicsMethod parseForwardDynamicsMethod(const std::string& name);

/// Models with at least this many independent DOF m use constraint embedding under Automatic;
/// smaller ones the direct method, whose dense m×m factorisation costs little there. Measured
/// 2026-12-21 after H_y was formed without the n×n M (docs/benchmarks.md, -O3 -march=native, CPU
/// time, medians): RH5 leg (m = 6) direct 2.1 µs, embedding 3.4 µs; RH5 legs with free flyer
/// (m = 18) 5.0 and 7.5 µs; full RH5 (m = 38) 13.3 and 16.0 µs; a chain of k lambdas (m = k, the
/// deepest tree per DOF) 16.0 and 16.7 µs at k = 32, 22.9 and 20.9 µs at k = 40.
inline constexpr int kEmbeddingFromDof = 40;

/// What Automatic resolves to for the model: Direct for m < kEmbeddingFromDof, else Embedding.
/// Never Implicit, which is always slower (it works on the n-DOF tree plus n_c constraints).
ForwardDynamicsMethod automaticForwardDynamicsMethod(const HybridModel& model);
/// `method` with Automatic resolved.
ForwardDynamicsMethod resolveForwardDynamicsMethod(const HybridModel& model, ForwardDynamicsMethod method);

/// Forward dynamics from actuator forces τ_u (p) by `method`; semantics of forwardDynamics.
void forwardDynamics(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                     ConstVectorRef tau_u, ForwardDynamicsMethod method, const ExternalForces* f_ext = nullptr);
/// Forward dynamics from independent-joint forces τ_y (m) by `method`; semantics of
/// forwardDynamicsIndependent.
void forwardDynamicsIndependent(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                                ConstVectorRef tau_y, ForwardDynamicsMethod method,
                                const ExternalForces* f_ext = nullptr);

}  // namespace spindle
