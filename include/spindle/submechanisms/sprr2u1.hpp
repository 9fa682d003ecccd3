#pragma once
/// @file sprr2u1.hpp
/// @brief The RH5 ankle 2-SPRR+1U (book ch. 4.2; HyRoDyn type "2SPRR+1U"), closed analytically.

#include <array>
#include <string>
#include <vector>

#include "spindle/spatial/se3.hpp"
#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// Options of the forward map u → y (Newton on the closed-form inverse kinematics).
struct Sprr2u1Options {
  double tolerance = 1e-13;  ///< on ‖u − IK(y)‖∞ [m]
  int max_iterations = 20;   ///< Newton steps of independentFromActuated
  int seed_grid = 48;        ///< forwardSolutions: seeds per angle over (−π, π]²
};

/// A central universal joint (roll θ, then pitch φ about the rolled axis) carries the foot; two
/// legs S-P-R-R join the shank to it. Leg i: a spherical joint at the shank point s_i (in the tree
/// two revolutes B_i1, B_i2 with a common origin), the actuated prismatic rod Act_i, a revolute at
/// the rod end k_i and the offset link of length r to a revolute E_i on the foot with axis n̂. The
/// rod end moves on the circle of radius r about the E_i axis. y = (θ, φ) in spec.independent
/// order, u = the two rod coordinates (the prismatic joints' values, zero at the URDF's q = 0).
///
/// Geometry comes from the module URDF assembled at q = 0 (the rod end k_i is the origin of the
/// Act_i child link). Joints are recognised by their place in the tree: roll hangs from the root
/// and carries pitch; the two E joints hang from the pitch link; B_i1 hangs from the root, B_i2
/// from B_i1, Act_i from B_i2; leg i is the one of spec.active[i], its E joint the one nearest to
/// its rod end.
///
/// Inverse kinematics (book eqs. 4.1–4.3), with δ_i = s_i − c_i (c_i the circle centre on the E_i
/// axis), w = n̂·δ_i, ρ = ‖n̂ × δ_i‖ and the rod end at angle β_i from the projection of s_i:
///   d_i² = w² + ρ² + r² − 2 r ρ cos β_i,   β_i = 0 in the book: d_i² = w² + (ρ − r)²   (eq. 4.2).
/// β_i = 0 makes the rod perpendicular to the circle's tangent t, the axis of the revolute at k_i
/// (nearest-point branch). The published RH5 URDFs round their angles to ~1e-5 rad, which leaves
/// the rod up to 1.3e-3 rad off t at q = 0; the revolute's axis τ_i is then t made perpendicular
/// to the rod at q = 0 (fixed in the E link), and τ·(s − k) = 0 gives β_i in closed form
/// (ρ (τ_m cos β − τ_t sin β) = τ_m r − τ_n w; τ = t gives β = 0). This is the universal cut joint
/// (rod spin, τ) at the rod end of a NUMERICAL model of the same URDF. The passive angles follow in
/// closed form (E_i from k_i on the circle, B_i1, B_i2 from pointing the rod at k_i, the prismatic
/// coordinate from ‖k_i − s_i‖), G and g by differentiating these relations (rigid-body velocity
/// and acceleration of k_i, the rod-end condition, the 3×3 leg Jacobian).
///
/// A prismatic axis that misses s_i (LLAnkle's Act1 is tilted by 1.1e-4 rad) makes the rod axis
/// differ from the line s_i k_i; β_i is then polished by Newton on the exact condition (rod axis
/// ⊥ τ) from the closed form, two steps for such rounding. Legs whose rod passes through s_i (the
/// book's, LRAnkle's) take no step.
class Sprr2u1Module final : public Submechanism {
 public:
  /// One S-P-R-R leg, resolved from the URDF at q = 0.
  struct Leg {
    // Foot side, in the frame of the pitch link (the foot).
    Vector3 c;       ///< centre of the rod-end circle, on the E axis [m]
    Vector3 n;       ///< unit E axis n̂
    Vector3 m0;      ///< unit radial direction from c to the rod end at q = 0
    double r = 0.0;  ///< offset-link length (circle radius) [m]
    // Shank side, in the module's base frame.
    Vector3 s;  ///< S-joint centre s_i (origin of B_i1) [m]
    /// Axis τ of the revolute at the rod end in the rod end's frame (n̂, m̂, t): (0, 0, 1) in the
    /// book; see the class comment.
    Vector3 tau = Vector3::UnitZ();
    double tau_plane = 1.0;     ///< ‖(τ_m, τ_t)‖
    double tau_phase = 0.0;     ///< atan2(τ_t, τ_m)
    double beta_branch = 1.0;   ///< which of the two rod-end solutions holds q = 0
    Matrix3 R1;                 ///< B_i1 joint frame in the base frame
    Vector3 a1;                 ///< B_i1 axis in its joint frame
    Matrix3 R12;                ///< B_i2 joint frame in the B_i1 link frame (origin at s_i)
    Vector3 a2;                 ///< B_i2 axis in its joint frame
    Vector3 o;                  ///< rod end in the B_i2 link frame at zero stroke [m]
    Vector3 a;                  ///< prismatic axis in the B_i2 link frame: rod end = o + d a
    bool rod_through_s = true;  ///< the prismatic line passes through s_i (β_i needs no polish)
    double stroke_sign = 1.0;   ///< root of ‖o + d a‖ = d_i that gives d = 0 at q = 0
    double u_branch = 1.0;      ///< which of the two B_i1/B_i2 solutions holds q = 0
    // Derived from the above for the closure.
    double inv_tau_plane = 1.0;  ///< 1 / tau_plane
    double tau_cos = 0.0;        ///< cos of tau_phase
    double tau_sin = 1.0;        ///< sin of tau_phase
    double oa = 0.0;             ///< o·a [m]
    double disc0 = 0.0;          ///< (o·a)² − ‖o‖² [m²]
    Vector3 w1;                  ///< B_i1 axis in the base frame
    Vector3 a2_0;                ///< B_i2 axis in the base frame at b1 = b2 = 0
    Vector3 a_0;                 ///< prismatic axis in the base frame at b1 = b2 = 0
    Vector3 o_0;                 ///< o in the base frame at b1 = b2 = 0 [m]
    Vector3 w12;                 ///< w1 × a2_0
    Vector3 a2_x_a_0;            ///< a2_0 × a_0
    double a2_a_0 = 0.0;         ///< a2_0·a_0
    double c12 = 0.0;            ///< w1·a2_0
    double inv_ww12 = 1.0;       ///< 1 / ‖w12‖²
    ///@{
    int iE = -1, iB1 = -1, iB2 = -1, iAct = -1;  ///< module coordinates (indices into q) of E_i, B_i1, B_i2, Act_i
    ///@}
  };

  /// Loads spec.file_path; `source_file` names the submechanism file in messages. Throws
  /// ModelError (naming the URDF, the module and the reason) if the tree is not a 2-SPRR+1U.
  Sprr2u1Module(const ModuleSpec& spec, const std::string& source_file, const Sprr2u1Options& options = {});

  std::string typeName() const override { return "2-SPRR+1U"; }
  /// The reference state y = 0 with q = γ(0) (= 0 for a URDF assembled at q = 0), G and G_u.
  ModuleState createState() const override;
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  /// Newton on the closed-form IK, y ← y + A⁻¹(u − IK(y)) with A = ∂u/∂y, from s.y.
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;

  /// IK: the actuator coordinates u [m] for y (roll θ and pitch φ [rad], in spec.independent
  /// order). Throws NumericalError outside the workspace.
  Eigen::Vector2d actuated(const Eigen::Vector2d& y) const;
  /// The book's actuator lengths d_i = ‖k_i − s_i‖ [m] for y [rad] (Table 4.1 / eq. 4.2).
  Eigen::Vector2d rodLengths(const Eigen::Vector2d& y) const;
  /// A = ∂u/∂y [m/rad] at y [rad], the inverse of the book's Jacobian J (eq. 4.15: ẏ = J u̇, J = A⁻¹).
  Eigen::Matrix2d actuatorJacobian(const Eigen::Vector2d& y) const;
  /// Dexterity c(J) = σ_min/σ_max of the actuator Jacobian (book §4.2; the same for A and A⁻¹).
  double inverseConditionNumber(const Eigen::Vector2d& y) const;
  /// All real solutions y ∈ (−π, π]² [rad] of IK(y) = u [m] on the nearest-point branch (book ch. 4.2.4:
  /// up to 8, 6 on the Table 4.1 geometry for d = (221, 228.3) mm): Newton from a seed grid,
  /// duplicates merged; sorted by distance from y = 0. Empty if there is none.
  std::vector<Eigen::Vector2d> forwardSolutions(const Eigen::Vector2d& u) const;
  /// forwardSolutions as the interface's assembly modes.
  std::vector<VectorX> assemblyModes(ConstVectorRef u) const override;

  /// Leg i (0 or 1: the leg of spec.active[i]).
  const Leg& leg(int i) const { return legs_[i]; }
  /// Module coordinates (indices into q) of roll and pitch.
  ///@{
  int rollIndex() const { return i_roll_; }
  int pitchIndex() const { return i_pitch_; }
  ///@}

 private:
  struct Pose;
  struct LegState;
  struct Polish;
  Pose footPose(const Eigen::Vector2d& y) const;
  // Each returns nullptr, or why y is outside the workspace.
  /// Places the rod end at angle β (cos β, sin β) on its circle; the stroke from its distance to s.
  const char* placeRodEnd(const Leg& leg, double cos_beta, double sin_beta, LegState& l) const;
  /// B_i1, B_i2 pointing the rod at the rod end and the leg's axes.
  static const char* pointRod(const Leg& leg, LegState& l);
  /// The leg Jacobian's inverse and the sensitivity of the rod-end condition.
  static const char* legJacobian(const Leg& leg, LegState& l);
  /// The circle of the rod end for the foot pose and the rod end at the closed-form β.
  const char* placeCircle(const Leg& leg, const Pose& foot, LegState& l) const;
  /// Both legs for the foot pose: closed-form β, then the S joint (and the polish).
  const char* solveLegs(const Pose& foot, std::array<LegState, 2>& l) const;
  /// The stages of solveLegs: the closed form of both legs, the Newton polish of the rod-end
  /// condition, and its convergence check with the final leg Jacobians.
  const char* closedFormLegs(const Pose& foot, std::array<LegState, 2>& l) const;
  const char* polishLegs(std::array<LegState, 2>& l, std::array<Polish, 2>& polish) const;
  const char* finishPolish(std::array<LegState, 2>& l, const std::array<Polish, 2>& polish) const;
  /// One Newton step of the rod-end condition of a leg whose rod axis misses s.
  const char* polishStep(const Leg& leg, LegState& l, Polish& state) const;
  /// u (and A = ∂u/∂y if asked) for y; nullptr, or why y is outside the workspace.
  const char* evaluateActuators(const Eigen::Vector2d& y, Eigen::Vector2d& u, Eigen::Matrix2d* A) const;
  /// Newton from y with at most max_iterations steps; nullptr, or why it did not converge.
  const char* solveForward(const Eigen::Vector2d& u, Eigen::Vector2d& y, int max_iterations) const;
  void closeAt(const Eigen::Vector2d& y, const Eigen::Vector2d& yd, ModuleState& s) const;
  [[noreturn]] void fail(const std::string& reason) const;

  std::string source_;
  Sprr2u1Options options_;
  // The central U: placements of the roll and pitch joints (roll in the base frame, pitch in the
  // roll link) and their axes in the joint frames.
  SE3 X_roll_, X_pitch_;
  Vector3 a_roll_, a_pitch_;
  Motion xi_roll_;  ///< unit twist of the roll joint (base frame)
  /// The pitch joint frame, its origin relative to the roll joint's and the pitch axis in the
  /// base frame are [0] cos θ + [1] sin θ + [2] (1 − cos θ) of the roll angle θ.
  std::array<Matrix3, 3> roll_frame_;
  std::array<Vector3, 3> roll_origin_, roll_axis_;
  int i_roll_ = 0, i_pitch_ = 1;  ///< module coordinates
  int y_roll_ = 0, y_pitch_ = 1;  ///< positions in y (spec.independent order)
  std::array<Leg, 2> legs_;
  double length_scale_ = 1.0;  ///< for relative tolerances [m]
};

/// Factory of the registry's "2-SPRR+1U" row.
SubmechanismPtr createSprr2u1Module(const ModuleSpec& spec, const std::string& source_file);

}  // namespace spindle
