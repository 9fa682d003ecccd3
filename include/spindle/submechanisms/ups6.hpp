#pragma once
/// @file ups6.hpp
/// @brief The Stewart–Gough platform of type 6-UPS (book §2.1 and ch. 14: the RECUPERA torso),
/// closed analytically.

#include <array>
#include <string>
#include <vector>

#include "spindle/error.hpp"
#include "spindle/model/joint.hpp"
#include "spindle/spatial/se3.hpp"
#include "spindle/submechanisms/platform_chain.hpp"
#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// Options of the 6-UPS module.
struct Ups6Options {
  double tolerance = 1e-13;  ///< of the forward map u → y, on ‖u − IK(y)‖∞ [m]
  int max_iterations = 50;   ///< Newton steps of independentFromActuated
  /// Poses whose leg joints (U angles, rod strokes) leave their URDF limits are outside the
  /// workspace (a rod too short or too long). The NUMERICAL module does not check limits.
  bool enforce_leg_limits = true;
};

/// The platform hangs from the module's base link through a chain of six independent 1-DOF joints
/// (revolute or prismatic, e.g. x, y, z, roll, pitch, yaw): they give the platform pose T(y), the
/// platform is the link of the last one. Six legs U-P-S join the base to the platform. Leg i: the
/// U at the base point b_i (two revolutes U_i1, U_i2 with a common origin), the actuated prismatic
/// rod P_i, and the rod end k_i (the origin of the P_i child link) pinned to the platform point
/// p_i by a spherical cut joint (not in the tree), where k_i is at the URDF's q = 0.
/// y = the six chain coordinates in spec.independent order, u = the six rod strokes (the prismatic
/// joints' values, zero at q = 0).
///
/// Inverse kinematics (closed form): k_i = T(y) p_i, the rod length ℓ_i = ‖k_i − b_i‖; with the
/// rod end in the U_i2 frame at o + d a (the prismatic line need not pass through b_i) the stroke
/// is the root of ‖o + d a‖ = ℓ_i that is 0 at q = 0, and the U angles point o + d a at k_i − b_i
/// (Paden–Kahan subproblem 2, the branch of q = 0). G: the chain's twists give the velocity of
/// each k_i, and each leg's 3×3 Jacobian J_i = [w₁ × r, w₂ × r, w₃] (r = k_i − b_i) is inverted in
/// closed form; g from the same relation differentiated once more. Allocation-free.
///
/// Forward kinematics u → y: Newton on the IK from the previous y (s.y), damped near the
/// workspace edge. A Stewart platform has up to 40 assembly modes for one u; only the one
/// continuous with the previous configuration is returned; platformPoses(u) finds all of them
/// (polynomial continuation) and assemblyModes(u) those inside the workspace.
class Ups6Module final : public Submechanism {
 public:
  /// One U-P-S leg, resolved from the URDF at q = 0.
  struct Leg {
    Vector3 p;                 ///< platform point p_i (rod end at q = 0), in the platform frame [m]
    Vector3 b;                 ///< U centre b_i (origin of U_i1), in the base frame [m]
    Matrix3 R1;                ///< U_i1 joint frame in the base frame
    Vector3 a1;                ///< U_i1 axis in its joint frame
    Matrix3 R12;               ///< U_i2 joint frame in the U_i1 link frame (origin at b_i)
    Vector3 a2;                ///< U_i2 axis in its joint frame
    Vector3 o;                 ///< rod end in the U_i2 link frame at zero stroke [m]
    Vector3 a;                 ///< prismatic axis in the U_i2 link frame: rod end = o + d a
    double stroke_sign = 1.0;  ///< root of ‖o + d a‖ = ℓ_i that gives d = 0 at q = 0
    double u_branch = 1.0;     ///< which of the two U solutions holds q = 0
    JointLimits lim1;          ///< URDF limits of U_i1
    JointLimits lim2;          ///< URDF limits of U_i2
    JointLimits lim_act;       ///< URDF limits of P_i (the stroke)
    int iU1 = -1;              ///< module coordinate (index into q) of U_i1
    int iU2 = -1;              ///< module coordinate of U_i2
    int iAct = -1;             ///< module coordinate of P_i
  };

  /// One joint of the platform chain (base outward), resolved from the URDF.
  using ChainJoint = PlatformJoint;

  /// Loads spec.file_path (the module URDF or a spanning tree containing the module);
  /// `source_file` names the submechanism file in messages. Throws ModelError (naming the URDF,
  /// the module and the reason) if the tree is not a 6-UPS; NotClosedForm (a ModelError) if its
  /// topology is one but the geometry does not fit the closed form (createUps6Module then closes
  /// it numerically).
  Ups6Module(const ModuleSpec& spec, const std::string& source_file, const Ups6Options& options = {});

  /// The topology is a 6-UPS but the closed form does not apply (U revolutes that do not share an
  /// origin, parallel U axes, singular reference configuration).
  class NotClosedForm : public ModelError {
   public:
    using ModelError::ModelError;
  };

  std::string typeName() const override { return "6-UPS"; }
  /// The reference state y = 0 with q = γ(0) = 0, G and G_u.
  ModuleState createState() const override;
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  /// Newton on the closed-form IK, y ← y + A⁻¹(u − IK(y)), from s.y.
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;

  /// IK: the rod strokes u [m] for y [m, rad] (spec.independent order). Throws NumericalError
  /// outside the workspace.
  Vector6 actuated(const Vector6& y) const;
  /// The rod lengths ℓ_i = ‖k_i − b_i‖ [m] (U centre to platform point) for y.
  Vector6 rodLengths(const Vector6& y) const;
  /// The actuator Jacobian A = ∂u/∂y (6×6, u̇ = A ẏ) at y.
  Matrix6 actuatorJacobian(const Vector6& y) const;
  /// Inverse condition number σ_min/σ_max of A at y (0 at an actuation singularity, 1 at best).
  double inverseConditionNumber(const Vector6& y) const;
  /// The platform pose T(y) in the base frame.
  SE3 platformPose(const Vector6& y) const;
  /// Every real assembly for rod strokes u [m]: the platform poses whose U centre to platform
  /// point distances are the rod lengths of u, joint limits not applied, the one nearest the
  /// reference pose first (mirror images through a planar base included). Found by total-degree
  /// polynomial continuation on 12 quadratics in (p, R) (4096 paths; seconds, not for a control
  /// loop), polished by real Newton; empty if none. Throws NumericalError for a non-finite u.
  std::vector<SE3> platformPoses(const Vector6& u) const;
  /// Every assembly mode inside the workspace: the y of each of platformPoses(u) whose joints are
  /// within the URDF limits (the platform chain inverted by Newton, then Newton on the IK), nearest
  /// y = 0 first; empty if none.
  std::vector<VectorX> assemblyModes(ConstVectorRef u) const override;

  /// Leg i (0..5: the leg of spec.active[i]).
  const Leg& leg(int i) const { return legs_[static_cast<std::size_t>(i)]; }
  /// Joint k of the platform chain, k = 0 at the base.
  const ChainJoint& chainJoint(int k) const { return chain_[static_cast<std::size_t>(k)]; }
  /// Platform link name (the link of the last chain joint).
  const std::string& platformLink() const { return platform_link_; }
  /// Base link name (the parent of the first chain joint and of every U_i1).
  const std::string& baseLink() const { return base_link_; }

 private:
  struct Pose;
  struct LegState;
  Pose pose(const Vector6& y) const;
  /// The leg for the platform pose; nullptr, or why the pose is outside the workspace.
  const char* solveLeg(const Leg& leg, const Pose& P, LegState& l) const;
  /// u (and A if not null) at y; nullptr, or why y is outside the workspace (and the leg, if one).
  const char* evaluateActuators(const Vector6& y, Vector6& u, Matrix6* A, int* bad_leg = nullptr) const;
  const char* solveForward(const Vector6& u, Vector6& y) const;
  void closeAt(const Vector6& y, const Vector6& yd, ModuleState& s) const;
  [[noreturn]] void fail(const std::string& reason) const;
  [[noreturn]] void failAt(const Vector6& y, const char* why, int bad_leg) const;

  std::string source_;
  Ups6Options options_;
  std::array<ChainJoint, 6> chain_;
  std::array<Leg, 6> legs_;
  double length_scale_ = 1.0;
  std::string platform_link_, base_link_;
};

/// Factory of the registry's "6-UPS" row. A file whose topology is a 6-UPS but whose geometry
/// does not fit the closed form becomes a NumericalModule with spherical cut joints (three
/// translations at each rod end), with a note.
SubmechanismPtr createUps6Module(const ModuleSpec& spec, const std::string& source_file);

}  // namespace spindle
