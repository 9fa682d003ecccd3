#pragma once
/// @file numerical.hpp
/// @brief A module closed numerically from its cut joints (book §7.4.1.3, Algorithms 7.1, 7.2).

#include "spindle/model/model.hpp"
#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// Options of the Newton solves.
struct NumericalOptions {
  double tolerance = 1e-13;  ///< on the constraint residual ‖φ‖∞ [m, rad]
  int max_iterations = 50;   ///< Newton steps per solve before it counts as not converged
};

/// The implicit constraints φ(q) = 0 of the module's cut joints are solved by Newton's method for
/// the dependent joints, warm-started from the previous solution. Each cut joint k joins a
/// predecessor body p and a successor body s; as in HyRoDyn, the cut-joint frame is the
/// predecessor's frame, and where the successor holds it follows from the module URDF assembled at
/// q = 0 (eqs. 18.1–18.4). Translational axes constrain the position of that point in the cut
/// frame. Rotational axes say which cut joint was removed, and are closed exactly at position level:
/// two rotational axes c₁, c₂ mean a revolute cut joint about f = c₁ × c₂; one axis c means a
/// universal joint with its first axis f₁ fixed in the predecessor (the cut frame's z axis made
/// orthogonal to c, or its y axis when c is along z) and its second f₂ = f₁ × c in the successor;
/// three mean a weld in rotation. (Constraining the relative angular velocity about axes fixed in
/// one body, as RBDL does, is not integrable for a universal joint and makes G inconsistent with
/// γ away from the reference.)
///
/// With K = ∂φ/∂q split into independent and dependent columns, G = Q_iᵀ + Q_dᵀ G_d with
/// G_d = −K_d⁺ K_i (eq. 7.51; the printed Algorithm 7.1 drops the minus sign) and g = Q_dᵀ K_d⁺ k
/// with K q̈ = k (eq. 7.58). K_d⁺ is a least-squares solve, exact for redundant (rank-deficient)
/// planar constraint sets.
class NumericalModule final : public Submechanism {
 public:
  /// Loads spec.file_path (the module URDF), or `tree_urdf` when the spec names none: then the
  /// loops are closed on the spanning tree itself, the joints outside the module held at zero
  /// (they move predecessor and successor bodies alike). `source_file` names the submechanism file
  /// in messages.
  NumericalModule(const ModuleSpec& spec, const std::string& source_file, const std::string& tree_urdf = "",
                  const NumericalOptions& options = {});

  std::string typeName() const override { return "NUMERICAL"; }
  ModuleState createState() const override;
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;

  /// The module URDF actually used (spec.file_path or the spanning tree).
  const std::string& urdfFile() const { return urdf_; }
  /// Constraint residual φ(q) [m for translational rows, dimensionless (≈ rad) for rotational
  /// ones] at the module configuration q (size: constraintRows()).
  VectorX residual(ConstVectorRef q) const;
  /// The module's own tree model (from its URDF).
  const Model& model() const { return model_; }
  /// Number of constraint rows: the constrained directions of all cut joints.
  int constraintRows() const { return rows_; }
  /// The cut-joint constraints at the module configuration (q, q̇) (sizes n, n): φ(q) (rows),
  /// K = ∂φ/∂q (rows × n) and k = −K̇ q̇ (rows), so that φ̈ = 0 reads K q̈ = k (eq. 7.28).
  /// `s` is a state of this module (createState()), used as workspace; its closure is untouched.
  /// Allocation-free.
  void constraints(ConstVectorRef q, ConstVectorRef qd, ModuleState& s, Eigen::Ref<VectorX> phi, Eigen::Ref<MatrixX> K,
                   Eigen::Ref<VectorX> k) const;
  /// Module coordinates of the dependent joints the loop constraints leave undetermined at first
  /// order, which the closure holds at their reference (0); see the notes.
  const std::vector<int>& heldJoints() const { return locked_idx_; }
  std::vector<std::string> notes() const override { return notes_; }
  /// Adds a remark (e.g. why a module of an analytical type is closed numerically).
  void addNote(const std::string& note) { notes_.push_back(note); }

  /// One cut joint, resolved against the module model.
  struct Cut {
    ///@{
    int pred_frame = 0, succ_frame = 0;  ///< indices into model().frames of the predecessor and successor links
    ///@}
    SE3 succ_T_cut;  ///< ˢT_k, computed at q = 0
    /// One row per constraint axis. Translational rows: φ = aᵀ p_rel, with a the axis. Rotational
    /// rows: φ = aᵀ (R_rel b), with a fixed in the predecessor and b in the successor, chosen from
    /// the cut joint's type (see the class comment), so that φ̇ = cᵀ ω_rel at the solution.
    std::vector<bool> rotational;
    ///@{
    std::vector<Vector3> a, b;  ///< per row: unit a, and b (rotational rows; zero for translational), see `rotational`
    ///@}
  };

 private:
  struct Work;
  // The steps of the constructor, in this order (`who` names the module in messages).
  void loadModel(const std::string& tree_urdf, const std::string& who);
  void indexJoints(const std::string& who);
  void buildCuts(const std::string& who);
  void holdUndeterminedJoints(const VectorX& q0, const std::string& who);
  void evaluate(Work& w, const VectorX& q, bool with_jacobian) const;
  /// w.k = −K̇ q̇ at w.qm (set by evaluate) and q̇ = w.qd.
  void constraintBias(Work& w) const;
  enum class Solve { Converged, Diverged, Singular };
  Solve newton(Work& w, const std::vector<int>& free_idx) const;
  void solveAlongPath(Work& w, const VectorX& q_start, const std::vector<int>& fixed_idx, ConstVectorRef from,
                      ConstVectorRef to, const std::vector<int>& free_idx, const char* what) const;

  Model model_;
  std::string source_, urdf_;
  NumericalOptions options_;
  std::vector<Cut> cuts_;
  int rows_ = 0;
  std::vector<int> indep_idx_, dep_idx_;  ///< module joint indices of y and of the rest
  std::vector<int> nonactive_idx_;        ///< joints solved for when u is given
  std::vector<int> model_q_, model_v_;    ///< coordinates of the module's joints in model_
  std::vector<int> locked_idx_;           ///< dependent joints held at their reference
  std::vector<std::string> notes_;
};

}  // namespace spindle
