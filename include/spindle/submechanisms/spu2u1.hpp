#pragma once
/// @file spu2u1.hpp
/// @brief The RH5 torso and wrist 2-SPU+1U (book ch. 4.3; HyRoDyn type "2SPU+1U"), closed
/// analytically.

#include <array>
#include <string>
#include <vector>

#include "spindle/error.hpp"
#include "spindle/spatial/se3.hpp"
#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// Options of the forward map u → y (Newton on the closed-form inverse kinematics).
struct Spu2u1Options {
  double tolerance = 1e-13;  ///< on ‖u − IK(y)‖∞ [m]
  int max_iterations = 30;   ///< Newton steps of independentFromActuated
  int seed_grid = 48;        ///< forwardSolutions: seeds per angle over (−π, π]²
};

/// A central universal joint carries the platform: the independent joint that hangs from the
/// module's base link (the proximal one, U₁), then the other (U₂) on its link; the platform is
/// the link of U₂. Two legs S-P-U join the base to the platform. Leg i: the S joint at the base
/// point s_i (in the tree two revolutes B_i1, B_i2 with a common origin: the rod cannot spin, so
/// the cut joint at the rod end is spherical), the actuated prismatic rod Act_i, and the rod end
/// k_i (the origin of the Act_i child link) pinned to the platform point f_i, where k_i is at the
/// URDF's q = 0. y = the two U angles in spec.independent order, u = the two rod coordinates
/// (the prismatic joints' values, zero at q = 0).
///
/// Inverse kinematics (book §4.3, the 2-SPRR+1U with r = 0): the platform pose T(y) from the U,
/// the rod end k_i = T(y) f_i, the rod length d_i = ‖k_i − s_i‖. With the rod end in the B_i2
/// frame at o + d a (o and a from the Act_i placement; the prismatic line need not pass through
/// s_i), the stroke is the root of ‖o + d a‖ = d_i that is 0 at q = 0, and B_i1, B_i2 point
/// o + d a at k_i − s_i (Paden–Kahan subproblem 2, the branch of q = 0). G follows from
/// J ẋ_i = v_P(k_i), J = [w₁ × (k − s), w₂ × (k − s), w₃] (the leg's axes at the rod end), and
/// g from the same relation differentiated once more. Everything is closed form and
/// allocation-free; the forward map u → y is Newton on the IK from s.y (damped near the
/// workspace edge).
class Spu2u1Module final : public Submechanism {
 public:
  /// One S-P-U leg, resolved from the URDF at q = 0.
  struct Leg {
    Vector3 f;                 ///< platform point f_i (rod end at q = 0), in the platform frame [m]
    Vector3 s;                 ///< S-joint centre s_i (origin of B_i1), in the base frame [m]
    Matrix3 R1;                ///< B_i1 joint frame in the base frame
    Vector3 a1;                ///< B_i1 axis in its joint frame
    Matrix3 R12;               ///< B_i2 joint frame in the B_i1 link frame (origin at s_i)
    Vector3 a2;                ///< B_i2 axis in its joint frame
    Vector3 o;                 ///< rod end in the B_i2 link frame at zero stroke [m]
    Vector3 a;                 ///< prismatic axis in the B_i2 link frame: rod end = o + d a
    double stroke_sign = 1.0;  ///< root of ‖o + d a‖ = d_i that gives d = 0 at q = 0
    double u_branch = 1.0;     ///< which of the two B_i1/B_i2 solutions holds q = 0
    // Derived from the above for the closure.
    double oa = 0.0;        ///< o·a [m]
    double disc0 = 0.0;     ///< (o·a)² − ‖o‖² [m²]
    Vector3 w1;             ///< B_i1 axis in the base frame
    Vector3 a2_0;           ///< B_i2 axis in the base frame at b1 = b2 = 0
    Vector3 a_0;            ///< prismatic axis in the base frame at b1 = b2 = 0
    Vector3 o_0;            ///< o in the base frame at b1 = b2 = 0 [m]
    Vector3 w12;            ///< w1 × a2_0
    Vector3 a2_x_a_0;       ///< a2_0 × a_0
    double a2_a_0 = 0.0;    ///< a2_0·a_0
    double c12 = 0.0;       ///< w1·a2_0
    double inv_ww12 = 1.0;  ///< 1 / ‖w12‖²
    ///@{
    int iB1 = -1, iB2 = -1, iAct = -1;  ///< module coordinates (indices into q) of B_i1, B_i2, Act_i
    ///@}
  };

  /// Loads spec.file_path (the module URDF or a spanning tree containing the module);
  /// `source_file` names the submechanism file in messages. Throws ModelError (naming the URDF,
  /// the module and the reason) if the tree is not a 2-SPU+1U; NotClosedForm (a ModelError) if
  /// its topology is one but the geometry does not fit the closed form (createSpu2u1Module then
  /// closes it numerically).
  Spu2u1Module(const ModuleSpec& spec, const std::string& source_file, const Spu2u1Options& options = {});

  /// The topology is a 2-SPU+1U but the closed form does not apply (S revolutes that do not
  /// share an origin, parallel S axes, singular reference configuration).
  class NotClosedForm : public ModelError {
   public:
    using ModelError::ModelError;
  };

  std::string typeName() const override { return "2-SPU+1U"; }
  /// The reference state y = 0 with q = γ(0) = 0, G and G_u.
  ModuleState createState() const override;
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  /// Newton on the closed-form IK, y ← y + A⁻¹(u − IK(y)) with A = ∂u/∂y, from s.y.
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;

  /// IK: the actuator coordinates u [m] for y (the two U angles [rad], spec.independent order).
  /// Throws NumericalError outside the workspace.
  Eigen::Vector2d actuated(const Eigen::Vector2d& y) const;
  /// The book's actuator lengths d_i = ‖k_i − s_i‖ [m] for y [rad] (book Table 4.4 / §4.3).
  Eigen::Vector2d rodLengths(const Eigen::Vector2d& y) const;
  /// A = ∂u/∂y [m/rad] at y [rad] (the inverse of the book's Jacobian J, ẏ = J u̇).
  Eigen::Matrix2d actuatorJacobian(const Eigen::Vector2d& y) const;
  /// All real solutions y ∈ (−π, π]² [rad] of IK(y) = u [m]: Newton from a seed grid, duplicates
  /// merged, sorted by distance from y = 0 (so the one nearest the reference comes first). Empty
  /// if there is none.
  std::vector<Eigen::Vector2d> forwardSolutions(const Eigen::Vector2d& u) const;
  /// forwardSolutions as the interface's assembly modes.
  std::vector<VectorX> assemblyModes(ConstVectorRef u) const override;

  /// Leg i (0 or 1: the leg of spec.active[i]).
  const Leg& leg(int i) const { return legs_[i]; }
  /// Module coordinates (indices into q) of the proximal (U₁) and distal (U₂) joints of the central U.
  ///@{
  int proximalIndex() const { return i_u1_; }
  int distalIndex() const { return i_u2_; }
  ///@}
  /// Platform link and base link names (the link of U₂, the parent of U₁).
  ///@{
  const std::string& platformLink() const { return platform_link_; }
  const std::string& baseLink() const { return base_link_; }
  ///@}

 private:
  struct Pose;
  struct LegState;
  Pose platformPose(const Eigen::Vector2d& y) const;
  /// B_i1, B_i2 pointing the rod at the rod end, the leg's axes and the inverse of its Jacobian.
  static const char* pointRod(const Leg& leg, LegState& l);
  /// The leg for the platform pose; nullptr, or why y is outside the workspace.
  const char* solveLeg(const Leg& leg, const Pose& P, LegState& l) const;
  const char* evaluateActuators(const Eigen::Vector2d& y, Eigen::Vector2d& u, Eigen::Matrix2d* A) const;
  const char* solveForward(const Eigen::Vector2d& u, Eigen::Vector2d& y, int max_iterations) const;
  void closeAt(const Eigen::Vector2d& y, const Eigen::Vector2d& yd, ModuleState& s) const;
  [[noreturn]] void fail(const std::string& reason) const;

  std::string source_;
  Spu2u1Options options_;
  SE3 X_u1_, X_u2_;      ///< U₁ in the base frame, U₂ in the U₁ link
  Vector3 a_u1_, a_u2_;  ///< their axes in the joint frames
  Motion xi_u1_;         ///< unit twist of U₁ (base frame)
  /// The U₂ joint frame, its origin relative to U₁'s and the U₂ axis in the base frame are
  /// [0] cos θ + [1] sin θ + [2] (1 − cos θ) of the U₁ angle θ.
  std::array<Matrix3, 3> u1_frame_;
  std::array<Vector3, 3> u1_origin_, u1_axis_;
  int i_u1_ = 0, i_u2_ = 1;  ///< module coordinates
  int y_u1_ = 0, y_u2_ = 1;  ///< positions in y (spec.independent order)
  std::array<Leg, 2> legs_;
  double length_scale_ = 1.0;
  std::string platform_link_, base_link_;
};

/// Factory of the registry's "2-SPU+1U" row. A file whose topology is a 2-SPU+1U but whose
/// geometry does not fit the closed form becomes a NumericalModule with spherical cut joints
/// (three translations at each rod end), with a note.
SubmechanismPtr createSpu2u1Module(const ModuleSpec& spec, const std::string& source_file);

}  // namespace spindle
