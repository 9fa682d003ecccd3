#pragma once
/// @file algorithms.hpp
/// @brief The hybrid algorithms of book chapter 7: system state, inverse and forward dynamics in
/// independent and actuation space, mass matrices, Jacobians, inverse statics.

#include "spindle/algorithms/kinematics.hpp"
#include "spindle/algorithms/rnea.hpp"
#include "spindle/hybrid/hybrid_data.hpp"

namespace spindle {

/// Algorithm 7.3: (y, ẏ, ÿ) → (q, q̇, q̈) = (γ(y), G ẏ, G ÿ + g) and (u, u̇, ü) = Q (q, q̇, q̈),
/// module by module. y (nqy) [rad, m], ẏ and ÿ (m); a free flyer's block as in HybridData::y.
/// Results in data.q, qd, qdd (spanning tree) and data.u, ud, udd (actuators [m or rad] and
/// rates). Throws NumericalError if a module cannot close its loops at y, Error for wrong sizes.
void systemState(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd, ConstVectorRef ydd);

/// Forward system state: actuator state (u, u̇, ü) → (y, ẏ, ÿ) by each module's forward kinematics
/// (the assembly mode continuous with the previous state in `data`), then systemState.
/// ẏ = G_u⁻¹ u̇, ÿ = G_u⁻¹ (ü − Q g). u, u̇, ü have p entries [m or rad and their rates]. A module
/// without actuators (the free flyer) keeps data.y / data.yd / data.ydd of its block. Throws
/// NumericalError outside a module's workspace or at an actuation singularity (G_u singular).
void forwardSystemState(const HybridModel& model, HybridData& data, ConstVectorRef u, ConstVectorRef ud,
                        ConstVectorRef udd);

/// Algorithms 7.4/7.5: τ = RNEA(γ(y), G ẏ, G ÿ + g), τ_y = Gᵀ τ, τ_u = G_u⁻ᵀ τ_y per module
/// (eq. 7.39; pseudo-inverse for redundant actuation). y (nqy), ẏ, ÿ (m) as for systemState.
/// External wrenches as for rnea (one per tree body, in the body's frame [N m, N]). Results in
/// data.tau (n) and data.tau_y (m) [N m, N], data.tau_u (p) [N for prismatic, N m for revolute
/// actuators], and everything systemState writes. Throws NumericalError for a singular G_u.
void inverseDynamics(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                     ConstVectorRef ydd, const ExternalForces* f_ext = nullptr);

/// τ_u = G_u⁻ᵀ τ_y per module (the "simplified ID" of §18.5): actuator forces [N, N m] from
/// independent-joint forces τ_y (m entries) [N m, N], using the G_u of the last closure in `data`
/// (call systemState or inverseDynamics at y first). Writes data.tau_y and data.tau_u.
void actuatorForcesFromIndependent(const HybridModel& model, HybridData& data, ConstVectorRef tau_y);

/// Forward dynamics by the direct method (eq. 7.36): ÿ = (GᵀMG)⁻¹ (G_uᵀ τ_u − Gᵀ(C q̇ + g(q) + M g)
/// + Gᵀ Jᵀ W_ext). y (nqy), ẏ (m) as for systemState; τ_u has p entries [N, N m]; modules without
/// actuators (a free flyer) get no force. W_ext as for rnea (body frames). Result in data.ydd (m)
/// (free flyer: the body-twist derivative), data.qdd and data.udd, and data.tau_y = G_uᵀ τ_u.
/// Throws NumericalError if GᵀMG is not positive definite.
void forwardDynamics(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                     ConstVectorRef tau_u, const ExternalForces* f_ext = nullptr);

/// Forward dynamics from independent-joint forces τ_y (m entries) [N m, N; a free flyer's block a
/// body wrench (n, f) on the root link] instead of actuator forces. Results as forwardDynamics.
void forwardDynamicsIndependent(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                                ConstVectorRef tau_y, const ExternalForces* f_ext = nullptr);

/// H_y = GᵀMG (eq. 9.10) into data.Hy (m×m, returned): the inertia seen by ẏ, entries [kg m², kg m,
/// kg] by coordinate kinds. Also closes the loops at y with ẏ = 0 (data.q, data.modules).
const MatrixX& independentMassMatrix(const HybridModel& model, HybridData& data, ConstVectorRef y);

/// H_u = Tᵀ H_y T with T = blockdiag(1 for a free flyer, G_u,i⁻¹) (eq. 9.11): the inertia seen in
/// the coordinates (base twist, u̇). Into data.Hu (returned). Throws NumericalError for a singular
/// G_u, ModelError for a redundantly actuated module (no square G_u).
const MatrixX& actuationMassMatrix(const HybridModel& model, HybridData& data, ConstVectorRef y);

/// Frame Jacobian in independent space: J_y = J(q) G (6×m), rows (ω, v) in the representation
/// `ref` as for frameJacobian, so that the frame twist is J_y ẏ. `frame` indexes
/// HybridModel::tree.frames. Call after systemState or a mass matrix at y (it uses data.q and the
/// modules' G); updates data.tree placements.
void frameJacobianIndependent(const HybridModel& model, HybridData& data, int frame, ReferenceFrame ref,
                              Eigen::Ref<Matrix6X> Jy);
/// Frame Jacobian in actuation space: J_u = J_y T (6×m; free-flyer columns stay base twists), so
/// that the frame twist is J_u (base twist, u̇). Same preconditions as frameJacobianIndependent.
/// Throws NumericalError for a singular G_u, ModelError for a redundantly actuated module.
void frameJacobianActuation(const HybridModel& model, HybridData& data, int frame, ReferenceFrame ref,
                            Eigen::Ref<Matrix6X> Ju);
/// Centre-of-mass Jacobian in independent space (3×m), world frame: ċom = J ẏ [m/s]. Same
/// preconditions as frameJacobianIndependent; also writes data.tree.com.
void comJacobianIndependent(const HybridModel& model, HybridData& data,
                            Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jy);

/// Inverse statics: τ_u holding the robot at y against gravity and the external wrenches
/// (inverse dynamics with ẏ = ÿ = 0), gravity being HybridModel::tree.gravity. W_ext as for rnea.
/// Writes data.tau, data.tau_y [N m, N] and data.tau_u [N, N m], as inverseDynamics does.
void inverseStatics(const HybridModel& model, HybridData& data, ConstVectorRef y,
                    const ExternalForces* f_ext = nullptr);

}  // namespace spindle
