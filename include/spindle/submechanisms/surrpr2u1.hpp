#pragma once
/// @file surrpr2u1.hpp
/// @brief The RH5v2 / RH5 Manus wrist 2-SU[RRPR]+1U (book ch. 4.2, "2SPU+2RSU+1U"; HyRoDyn type
/// "2SURRPR+1U"), closed analytically.

#include <array>
#include <string>
#include <vector>

#include "spindle/error.hpp"
#include "spindle/spatial/se3.hpp"
#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// Options of the forward map u → y (Newton on the closed-form inverse kinematics).
struct Surrpr2u1Options {
  double tolerance = 1e-13;  ///< on ‖u − IK(y)‖∞ [m]
  int max_iterations = 30;   ///< Newton steps of independentFromActuated
  int seed_grid = 48;        ///< forwardSolutions: seeds per angle over (−π, π]²
};

/// A central universal joint carries the platform (U₁ hangs from the module's base link, U₂ from
/// U₁'s link; the platform is U₂'s link). Per side i, three chains close two loops:
/// - a crank C_i, a revolute from the base (axis n through c);
/// - a linear actuator: a revolute A_i from the base with the actuated prismatic rod Act_i on it,
///   whose rod end m (the origin of the Act_i link) is pinned to the crank: a planar lambda loop
///   (RRPR) in the plane normal to n, cut by a revolute about n at m;
/// - a coupler from the platform: a universal joint E1, E2 at the platform point e, the rod of
///   length l, and a universal joint R1, R2 at the rod end k (the origin of the R2 link), which
///   sits on the crank. The rod-end U and the cut make the book's spherical joint: the cut is a
///   revolute about f = (R1 axis × R2 axis at q = 0), fixed in the R2 link and in the crank.
///
/// The URDF at q = 0 is assembled: the points m and k and the axis f are read off it.
/// y = the two U angles in spec.independent order, u = the two rod coordinates (prismatic joint
/// values, zero at q = 0).
///
/// Closure, in closed form per side: the platform pose from y; e; k on the crank's circle through
/// k(0) and on the sphere of radius l about e (a circle–sphere intersection, book eqs. 4.7–4.10,
/// written here as a cos θ + b sin θ = c in the crank angle θ; the branch of q = 0); the crank
/// angle; m on the crank and the lambda loop (the stroke from ‖P(o + d a)‖ = ‖P(m − b)‖ in the plane
/// normal to n, then the A_i angle); the coupler's platform U pointing the rod at k and its rod-end
/// U pointing the R2 link's f along the crank's f (Paden–Kahan subproblem 2, branches of q = 0).
/// G and g come from one exact 6×6 solve of the coupler loop's twist equation and one 3×3 solve of
/// the lambda loop's point velocity per side (differentiated once more for g); nothing iterates.
/// The forward map u → y is Newton on the IK from s.y.
class Surrpr2u1Module final : public Submechanism {
 public:
  /// One side, resolved from the URDF at q = 0 (all vectors in the base frame unless stated).
  struct Side {
    Vector3 c;                  ///< crank joint origin [m]
    Vector3 n;                  ///< crank axis (unit)
    Matrix3 R_crank;            ///< crank joint frame
    Vector3 a_crank;            ///< crank axis in its joint frame
    Vector3 k_cp;               ///< centre of k's circle on the crank axis [m]
    Vector3 k_u;                ///< unit vector from that centre to k at q = 0
    double k_r = 0.0;           ///< radius of k's circle [m]
    Vector3 m0;                 ///< rod end m at q = 0 [m]
    Vector3 b;                  ///< actuator pivot A_i origin [m]
    Matrix3 R_act;              ///< A_i joint frame
    Vector3 a_act;              ///< A_i axis in its joint frame
    Vector3 o;                  ///< rod end in the A_i link frame at zero stroke [m]
    Vector3 a;                  ///< prismatic axis in the A_i link frame
    double stroke_sign = 1.0;   ///< root of the stroke quadratic that gives 0 at q = 0
    Vector3 e0;                 ///< platform point e (E1 origin) in the platform frame [m]
    Matrix3 R_e1;               ///< E1 joint frame in the platform frame
    Vector3 a_e1;               ///< E1 axis in its joint frame
    Matrix3 R_e12;              ///< E2 joint frame in the E1 link frame (common origin)
    Vector3 a_e2;               ///< E2 axis in its joint frame
    Vector3 rod;                ///< rod end k in the E2 link frame (R1 origin) [m]
    double l = 0.0;             ///< rod length ‖rod‖ [m]
    Matrix3 R_r1;               ///< R1 joint frame in the E2 link frame
    Vector3 a_r1;               ///< R1 axis in its joint frame
    Matrix3 R_r12;              ///< R2 joint frame in the R1 link frame (common origin)
    Vector3 a_r2;               ///< R2 axis in its joint frame
    Vector3 f2;                 ///< cut revolute axis in the R2 link frame
    Vector3 f1;                 ///< cut revolute axis in the crank link frame
    double crank_branch = 1.0;  ///< which circle–sphere intersection holds q = 0
    double e_branch = 1.0;      ///< which platform-U solution holds q = 0
    double r_branch = 1.0;      ///< which rod-end-U solution holds q = 0
    ///@{
    int iC = -1, iA = -1, iAct = -1, iE1 = -1, iE2 = -1, iR1 = -1, iR2 = -1;  ///< module coordinates
    ///@}
  };

  /// Loads spec.file_path (the module URDF or a spanning tree containing the module);
  /// `source_file` names the submechanism file in messages. Throws ModelError (naming the URDF,
  /// the module and the reason) if the tree is not a 2-SU[RRPR]+1U; NotClosedForm (a ModelError)
  /// if its topology is one but the geometry does not fit the closed form (the factory then closes
  /// it numerically).
  Surrpr2u1Module(const ModuleSpec& spec, const std::string& source_file, const Surrpr2u1Options& options = {});

  /// The topology is a 2-SU[RRPR]+1U but the closed form does not apply (U joints whose axes do
  /// not share an origin, a lambda loop that is not planar, a singular reference configuration).
  class NotClosedForm : public ModelError {
   public:
    using ModelError::ModelError;
  };

  std::string typeName() const override { return "2-SU[RRPR]+1U"; }
  /// The reference state y = 0 with q = γ(0) = 0, G and G_u.
  ModuleState createState() const override;
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  /// Newton on the closed-form IK, y ← y + A⁻¹(u − IK(y)) with A = ∂u/∂y, from s.y.
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;

  /// IK: the actuator coordinates u [m] for y [rad] (spec.independent order). Throws
  /// NumericalError outside the workspace.
  Eigen::Vector2d actuated(const Eigen::Vector2d& y) const;
  /// The book's actuator lengths q_i = ‖m_i − b_i‖ [m] for y [rad] (book §4.2 IK).
  Eigen::Vector2d rodLengths(const Eigen::Vector2d& y) const;
  /// A = ∂u/∂y [m/rad] at y [rad] (the inverse of the book's Jacobian J, ẏ = J u̇).
  Eigen::Matrix2d actuatorJacobian(const Eigen::Vector2d& y) const;
  /// All real solutions y ∈ (−π, π]² [rad] of IK(y) = u [m] on the module's assembly branch (the
  /// coupler-end and crank branches of its URDF at q = 0): Newton from a seed grid, duplicates
  /// merged, sorted by distance from y = 0. Empty if there is none.
  std::vector<Eigen::Vector2d> forwardSolutions(const Eigen::Vector2d& u) const;
  /// forwardSolutions as the interface's assembly modes.
  std::vector<VectorX> assemblyModes(ConstVectorRef u) const override;

  /// Side i (0 or 1: the side of spec.active[i]).
  const Side& side(int i) const { return sides_[i]; }
  /// Platform link and base link names (the link of U₂, the parent of U₁).
  ///@{
  const std::string& platformLink() const { return platform_link_; }
  const std::string& baseLink() const { return base_link_; }
  ///@}

 private:
  struct Pose;
  struct SideState;
  Pose platformPose(const Eigen::Vector2d& y) const;
  /// Positions of one side for the platform pose; nullptr, or why y is outside the workspace.
  const char* solveSide(const Side& sd, const Pose& P, SideState& st) const;
  /// Velocities (for the platform twist V) and, if `acc`, accelerations at ÿ = 0 of one side.
  static void sideRates(const SideState& st, const Motion& V, const Motion* A, Eigen::Matrix<double, 7, 1>& x);
  const char* evaluateActuators(const Eigen::Vector2d& y, Eigen::Vector2d& u, Eigen::Matrix2d* A) const;
  void closeAt(const Eigen::Vector2d& y, const Eigen::Vector2d& yd, ModuleState& s) const;
  [[noreturn]] void fail(const std::string& reason) const;

  std::string source_;
  Surrpr2u1Options options_;
  SE3 X_u1_, X_u2_;          ///< U₁ in the base frame, U₂ in the U₁ link
  Vector3 a_u1_, a_u2_;      ///< their axes in the joint frames
  int i_u1_ = 0, i_u2_ = 1;  ///< module coordinates
  int y_u1_ = 0, y_u2_ = 1;  ///< positions in y (spec.independent order)
  std::array<Side, 2> sides_;
  double length_scale_ = 1.0;
  std::string platform_link_, base_link_;
};

/// The 2-SU[RRPR]+1U as a NUMERICAL module spec on the same URDF: per side a revolute cut at the
/// rod end m (the in-plane translations, normal to the crank axis, in the Act_i link frame) and a
/// revolute cut at the coupler end k (three translations and the two rotations normal to f, in the
/// R2 link frame). Throws ModelError as the module's constructor does for a wrong topology.
ModuleSpec surrpr2u1NumericalSpec(const ModuleSpec& spec, const std::string& source_file);

/// Factory of the registry's "2-SU[RRPR]+1U" row. A file whose topology fits but whose geometry
/// does not fit the closed form becomes a NumericalModule (surrpr2u1NumericalSpec), with a note.
SubmechanismPtr createSurrpr2u1Module(const ModuleSpec& spec, const std::string& source_file);

}  // namespace spindle
