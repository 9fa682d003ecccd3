#pragma once
/// @file implicit_dynamics.hpp
/// @brief Forward dynamics with implicit loop constraints (book eq. 7.30): the spanning tree's
/// M q̈ + C = τ + Kᵀλ together with K q̈ = k from the cut joints of every parallel module. This is
/// the baseline generic engines use; it needs no loop-closure function, so it checks the explicit
/// closures (G, g) independently.
///
/// Constraints per module:
/// - NUMERICAL: its cut joints (NumericalModule::constraints). Joints the closure holds at their
///   reference (undetermined at first order) are held by a constraint q_j = 0 as well.
/// - 1-RRPR, 2-SPRR+1U, 2-SPU+1U: a NumericalModule built on the same spec with the type's natural
///   cut joints (the lambda: a revolute cut at the piston end, in-plane translations; the ankle: a
///   universal cut at each rod end, three translations and the rotation τ × rod; the torso/wrist:
///   a spherical cut at each rod end, three translations), on the URDF the module was built from.
/// - TRANSMISSION: the linear coupling q_d − G_d y − offset_d = 0 of its dependent joints.
/// - serial chains and the free flyer: none.
///
/// Baumgarte stabilisation (the form of RBDL, which HyRoDyn uses, with α = 1/T_stab [1/s]): each
/// row's acceleration constraint is φ̈ + 2α φ̇ + α² φ = 0, i.e. k ← −K̇q̇ − 2α φ̇ − α² φ with
/// φ̇ = K q̇, a critically damped error dynamics. α is the row's `baumgarte_stabilization_parameter`
/// (HyRoDyn's default 1e-5, i.e. practically none); rows without one in a file (analytical twins,
/// transmissions, held joints) take that default. ImplicitWorkspace::alpha may be changed.
///
/// Solution: the null-space method, module by module (K is block diagonal). A column-pivoting QR
/// of K_iᵀ gives the rank r_i, a particular solution q̈_p,i = K_i⁺ k_i and a basis Z_i of the null
/// space of K_i; then (ZᵀMZ) w = Zᵀ(τ − C − M q̈_p) and q̈ = q̈_p + Z w. Redundant constraint rows
/// (planar loops closed with spatial cut joints: rank(K_i) < rows) are handled exactly, as long
/// as they are consistent. A module whose rank differs from n_i − m_i (a singular configuration)
/// or whose redundant rows contradict the others throws NumericalError naming it.
///
/// ÿ and ü are selections of q̈: every implemented module's independent and actuated joints are
/// spanning-tree joints of it (a free flyer's y is its block of q).
///
/// Workspace: HybridData::implicit, built by the first call (or implicitWorkspace()); it loads the
/// module URDFs of the analytical twins. After that the implicit algorithms allocate nothing.

#include <memory>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "spindle/hybrid/algorithms.hpp"
#include "spindle/submechanisms/numerical.hpp"

namespace spindle {

/// One module's loop constraints and the workspace of its null-space solve.
struct ImplicitBlock {
  int module = 0;    ///< index in HybridModel::modules
  int row = 0;       ///< first row in ImplicitWorkspace::phi, K, k
  int rows = 0;      ///< constraint rows of the module
  int cut_rows = 0;  ///< of which from cut joints (the rest: held joints or the transmission)
  std::shared_ptr<const NumericalModule> cuts;  ///< cut-joint constraints, or null (transmission)
  ModuleState cut_state;                        ///< workspace of `cuts`
  std::vector<int> held;                        ///< module joints held at 0 by a constraint row each
  MatrixX K_linear;                             ///< transmission: φ = K_linear q − offset (rows × n)
  VectorX offset;                               ///< transmission offsets of the dependent joints
  MatrixX Kt;                                   ///< K_iᵀ (n × rows)
  Eigen::ColPivHouseholderQR<MatrixX> qr;       ///< of Kt
  MatrixX Q;                                    ///< the orthogonal factor (n × n): [range(K_iᵀ), null(K_i)]
  VectorX hh_work;                              ///< Householder workspace (n)
  VectorX pk;                                   ///< Pᵀ k (rows)
};

/// The implicit-constraint workspace of one HybridData. Built once for its model.
struct ImplicitWorkspace {
  /// Builds the constraint blocks of every module of `model` and sizes everything (the only
  /// allocation). Throws ModelError for a module the implicit dynamics cannot handle.
  explicit ImplicitWorkspace(const HybridModel& model);

  int rows = 0;                        ///< n_c: all constraint rows
  VectorX phi;                         ///< φ(q) (n_c)
  VectorX phid;                        ///< φ̇ = K q̇ (n_c)
  VectorX k;                           ///< the right-hand side of K q̈ = k, Baumgarte terms included (n_c)
  MatrixX K;                           ///< n_c × n, block diagonal by module (zero elsewhere)
  VectorX alpha;                       ///< Baumgarte parameter per row [1/s]
  std::vector<ImplicitBlock> blocks;   ///< the modules with constraints
  std::vector<int> block_of;           ///< per module: index into blocks, or −1
  std::vector<std::string> row_names;  ///< "module: cut joint axis" per row, for messages
  std::vector<int> y_index;            ///< per ÿ entry, its spanning-tree velocity index

  VectorX tau;                ///< spanning-tree forces (n)
  VectorX qdd_p;              ///< particular solution (n)
  VectorX bias;               ///< RNEA at q̈_p: M q̈_p + C q̇ + g − Jᵀ W (n)
  MatrixX MZ;                 ///< M Z (n × m)
  MatrixX H;                  ///< Zᵀ M Z (m × m)
  VectorX rhs;                ///< m
  Eigen::LLT<MatrixX> H_llt;  ///< Cholesky factor of H
  VectorX zero_m;             ///< zeros (m), for the state conversion
};

/// The workspace in data.implicit, built on first use (loads the analytical twins' URDFs).
/// Throws ModelError for a module type without implicit constraints.
ImplicitWorkspace& implicitWorkspace(const HybridModel& model, HybridData& data);

/// The loop constraints at a spanning-tree state (q: nq, q̇: n) into data.implicit: φ, φ̇, K and
/// k (with the Baumgarte terms). Returns the workspace.
const ImplicitWorkspace& loopConstraints(const HybridModel& model, HybridData& data, ConstVectorRef q,
                                         ConstVectorRef qd);

/// Forward dynamics with implicit constraints from a spanning-tree state (q: nq, q̇: n) and
/// spanning-tree forces τ (n; actuator forces at the actuated joints, or any joint forces). For
/// simulation: q may drift off the constraint manifold, and the Baumgarte terms pull it back.
/// Results: data.qdd, data.ydd, data.udd (selections of q̈); data.q, data.qd are set to q, q̇.
/// External wrenches as for rnea (body frames). Throws NumericalError for a singular
/// configuration, inconsistent redundant constraints or a mass matrix ZᵀMZ that is not positive
/// definite.
void forwardDynamicsImplicitTree(const HybridModel& model, HybridData& data, ConstVectorRef q, ConstVectorRef qd,
                                 ConstVectorRef tau, const ExternalForces* f_ext = nullptr);

/// Forward dynamics with implicit constraints; same semantics and units as forwardDynamics: the
/// state (y, ẏ) → (q, q̇) by the modules' loop closures (systemState), the actuator forces τ_u
/// (p) applied at the actuated spanning-tree joints, then forwardDynamicsImplicitTree.
/// data.tau_u = τ_u.
void forwardDynamicsImplicit(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                             ConstVectorRef tau_u, const ExternalForces* f_ext = nullptr);

/// The same with independent-joint forces τ_y (m) applied at the independent joints (whose rows
/// of G are unit rows, so Gᵀτ = τ_y as in forwardDynamicsIndependent). data.tau_y = τ_y.
void forwardDynamicsImplicitIndependent(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                                        ConstVectorRef tau_y, const ExternalForces* f_ext = nullptr);

}  // namespace spindle
