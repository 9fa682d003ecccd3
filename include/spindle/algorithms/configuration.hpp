#pragma once
/// @file configuration.hpp
/// @brief Operations on configurations: integration on the joint manifolds, differences, sampling.

#include <random>

#include "spindle/model/model.hpp"

namespace spindle {

/// A read-only coordinate vector argument: any dense double vector or segment, without a copy.
using ConstVectorRef = const Eigen::Ref<const VectorX>&;

/// q ⊕ v·dt: 1-DOF joints add, a free flyer moves on SE(3) by T ← T exp(dt·V) with V its body
/// twist (ω, v) in the root link's frame. q (size nq), v (size nv) [rad/s, m/s], dt [s]. Writes
/// into `q_out` (size nq); aliasing with q is allowed.
void integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, double dt, Eigen::Ref<VectorX> q_out);
/// The same, returning the new configuration (allocates it).
VectorX integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, double dt = 1.0);

/// q1 ⊖ q0: the velocity v (size nv) with integrate(q0, v, 1) = q1 (free flyer: log of T0⁻¹T1, a
/// body twist in the frame of T0). Units of v·1 s: [rad, m].
VectorX difference(const Model& model, ConstVectorRef q0, ConstVectorRef q1);

/// A random configuration: 1-DOF joints uniform within their limits (within ±π where a limit is
/// infinite or wider) [rad, m], a free flyer with position in [-1, 1]³ m in the world and a
/// uniformly random orientation.
VectorX randomConfiguration(const Model& model, std::mt19937& rng);

/// Checks size and finiteness of q, and unit quaternions to `tol`; throws spindle::Error naming
/// the first offending coordinate otherwise (NumericalError for a non-finite entry).
void checkConfiguration(const Model& model, ConstVectorRef q, double tol = 1e-6);
/// Checks the size (nv) and finiteness of a velocity-sized vector such as v, q̈ or τ; `what` names
/// it in the message.
void checkTangent(const Model& model, ConstVectorRef v, const char* what);

}  // namespace spindle
