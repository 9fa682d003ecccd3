#pragma once
/// @file algorithms.hpp
/// @brief The hybrid algorithms of book chapter 7: system state, inverse and forward dynamics in
/// independent and actuation space, mass matrices, Jacobians, inverse statics.

#include "spindle/algorithms/kinematics.hpp"
#include "spindle/algorithms/rnea.hpp"
#include "spindle/hybrid/hybrid_data.hpp"

namespace spindle {

/// Algorithm 7.3: (y, ẏ, ÿ) → (q, q̇, q̈) = (γ(y), G ẏ, G ÿ + g) and (u, u̇, ü) = Q (q, q̇, q̈),
/// module by module. Throws NumericalError if a module cannot close its loops at y.
void systemState(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd, ConstVectorRef ydd);

/// Forward system state: actuator state (u, u̇, ü) → (y, ẏ, ÿ) by each module's forward kinematics
/// (the assembly mode continuous with the previous state in `data`), then systemState.
/// ẏ = G_u⁻¹ u̇, ÿ = G_u⁻¹ (ü − Q g). A free flyer keeps data.y / data.yd / data.ydd of its block.
void forwardSystemState(const HybridModel& model, HybridData& data, ConstVectorRef u, ConstVectorRef ud,
                        ConstVectorRef udd);

/// Algorithms 7.4/7.5: τ = RNEA(γ(y), G ẏ, G ÿ + g), τ_y = Gᵀ τ, τ_u = G_u⁻ᵀ τ_y per module
/// (eq. 7.39; pseudo-inverse for redundant actuation). External wrenches as for rnea (body frames).
/// Results in data.tau, data.tau_y, data.tau_u. Throws NumericalError for a singular G_u.
void inverseDynamics(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                     ConstVectorRef ydd, const ExternalForces* f_ext = nullptr);

/// τ_u = G_u⁻ᵀ τ_y per module (the "simplified ID" of §18.5). Writes data.tau_u.
void actuatorForcesFromIndependent(const HybridModel& model, HybridData& data, ConstVectorRef tau_y);

/// Forward dynamics by the direct method (eq. 7.36): ÿ = (GᵀMG)⁻¹ (G_uᵀ τ_u − Gᵀ(C q̇ + g(q) + M g)
/// + Gᵀ Jᵀ W_ext). τ_u has p entries; a free flyer is unactuated. Result in data.ydd (and data.qdd,
/// data.udd via systemState). Throws NumericalError if GᵀMG is not positive definite.
void forwardDynamics(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                     ConstVectorRef tau_u, const ExternalForces* f_ext = nullptr);

/// Forward dynamics from independent-joint forces τ_y (m entries) instead of actuator forces.
void forwardDynamicsIndependent(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                                ConstVectorRef tau_y, const ExternalForces* f_ext = nullptr);

/// H_y = GᵀMG (eq. 9.10) into data.Hy; also closes the loops at y (data.q, data.modules).
const MatrixX& independentMassMatrix(const HybridModel& model, HybridData& data, ConstVectorRef y);

/// H_u = Tᵀ H_y T with T = blockdiag(1 for a free flyer, G_u,i⁻¹) (eq. 9.11): the inertia seen in
/// the coordinates (base twist, u̇). Into data.Hu.
const MatrixX& actuationMassMatrix(const HybridModel& model, HybridData& data, ConstVectorRef y);

/// Frame Jacobian in independent space: J_y = J(q) G (6×m), after systemState or a mass matrix at y.
void frameJacobianIndependent(const HybridModel& model, HybridData& data, int frame, ReferenceFrame ref,
                              Eigen::Ref<Matrix6X> Jy);
/// Frame Jacobian in actuation space: J_u = J_y T (6×m; free-flyer columns stay base twists).
void frameJacobianActuation(const HybridModel& model, HybridData& data, int frame, ReferenceFrame ref,
                            Eigen::Ref<Matrix6X> Ju);
/// Centre-of-mass Jacobian in independent space (3×m): ċom = J ẏ.
void comJacobianIndependent(const HybridModel& model, HybridData& data, Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jy);

/// Inverse statics: τ_u holding the robot at y against gravity and the external wrenches
/// (inverse dynamics with ẏ = ÿ = 0). Writes data.tau_y, data.tau_u.
void inverseStatics(const HybridModel& model, HybridData& data, ConstVectorRef y, const ExternalForces* f_ext = nullptr);

}  // namespace spindle
