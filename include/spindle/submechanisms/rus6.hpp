#pragma once
/// @file rus6.hpp
/// @brief The Stewart–Gough platform of type 6-RUS (book §2.1: CHARLIE's spine and neck), rotary
/// actuated, closed analytically.

#include <array>
#include <string>
#include <vector>

#include "spindle/error.hpp"
#include "spindle/model/joint.hpp"
#include "spindle/spatial/se3.hpp"
#include "spindle/submechanisms/platform_chain.hpp"
#include "spindle/submechanisms/rus_leg.hpp"
#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// Options of the 6-RUS module.
struct Rus6Options {
  double tolerance = 1e-13;  ///< of the forward map u → y, on ‖u − IK(y)‖∞ [rad]
  int max_iterations = 50;   ///< Newton steps of independentFromActuated
  /// Poses whose leg joints (crank and U angles) leave their URDF limits are outside the
  /// workspace. The NUMERICAL module does not check limits.
  bool enforce_leg_limits = true;
};

/// The platform hangs from the module's base link through a chain of six independent 1-DOF joints
/// (revolute or prismatic, e.g. x, y, z, roll, pitch, yaw), as in the 6-UPS (Ups6Module). Six legs
/// R-U-S join the base to the platform. Leg i: the actuated crank R_i (a revolute on the base, axis
/// through a_i), the U at the crank end c_i (two revolutes U_i1, U_i2 with a common origin, the
/// first on the crank link), a rod of fixed length, and the rod end k_i (the origin of the one
/// link fixed to the U_i2 link) pinned to the platform point p_i by a spherical cut joint (not in
/// the tree), where k_i is at the URDF's q = 0. y = the six chain coordinates in spec.independent
/// order, u = the six crank angles (zero at q = 0).
///
/// Inverse kinematics (closed form): k_i = T(y) p_i; the crank angle θ puts the crank end on the
/// sphere of radius L_i (the rod) about k_i: P cos θ + Q sin θ = R, solved by atan2 and acos on
/// the branch of q = 0; then the U angles point the rod at k_i − c_i (Paden–Kahan subproblem 2,
/// the branch of q = 0). G and g from each leg's 3×3 Jacobian [w₀ × (k − a), w₁ × r, w₂ × r]
/// (r = k − c), inverted in closed form. Allocation-free.
///
/// Forward kinematics u → y: Newton on the IK from the previous y (s.y), damped near the
/// workspace edge; only the assembly mode continuous with the previous configuration is returned.
/// For given crank angles the crank ends are fixed points, so platformPoses(u) is the 6-UPS's
/// continuation between them and the platform points, and assemblyModes(u) those in the workspace.
class Rus6Module final : public Submechanism {
 public:
  /// One R-U-S leg, resolved from the URDF at q = 0.
  using Leg = RusLeg;

  /// One joint of the platform chain (base outward), resolved from the URDF.
  using ChainJoint = PlatformJoint;

  /// Loads spec.file_path (the module URDF or a spanning tree containing the module);
  /// `source_file` names the submechanism file in messages. Throws ModelError (naming the URDF,
  /// the module and the reason) if the tree is not a 6-RUS; NotClosedForm (a ModelError) if its
  /// topology is one but the geometry does not fit the closed form (createRus6Module then closes
  /// it numerically).
  Rus6Module(const ModuleSpec& spec, const std::string& source_file, const Rus6Options& options = {});

  /// The topology is a 6-RUS but the closed form does not apply (U revolutes that do not share an
  /// origin, parallel U axes, a crank or U singular at the reference configuration).
  class NotClosedForm : public ModelError {
   public:
    using ModelError::ModelError;
  };

  std::string typeName() const override { return "6-RUS"; }
  /// The reference state y = 0 with q = γ(0) = 0, G and G_u.
  ModuleState createState() const override;
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  /// Newton on the closed-form IK, y ← y + A⁻¹(u − IK(y)), from s.y.
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;

  /// IK: the crank angles u [rad] for y [m, rad] (spec.independent order). Throws NumericalError
  /// outside the workspace.
  Vector6 actuated(const Vector6& y) const;
  /// The actuator Jacobian A = ∂u/∂y (6×6, u̇ = A ẏ) at y.
  Matrix6 actuatorJacobian(const Vector6& y) const;
  /// Inverse condition number σ_min/σ_max of A at y (0 at an actuation singularity, 1 at best).
  double inverseConditionNumber(const Vector6& y) const;
  /// The platform pose T(y) in the base frame.
  SE3 platformPose(const Vector6& y) const;
  /// Every real assembly for crank angles u [rad]: the platform poses whose crank end to platform
  /// point distances are the rod lengths, joint limits not applied, the one nearest the reference
  /// pose first. Total-degree polynomial continuation (4096 paths; seconds), as
  /// Ups6Module::platformPoses; empty if none. Throws NumericalError for a non-finite u.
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
  Pose pose(const Vector6& y) const;
  /// u (and A if not null) at y; nullptr, or why y is outside the workspace (and the leg, if one).
  const char* evaluateActuators(const Vector6& y, Vector6& u, Matrix6* A, int* bad_leg = nullptr) const;
  const char* solveForward(const Vector6& u, Vector6& y) const;
  void closeAt(const Vector6& y, const Vector6& yd, ModuleState& s) const;
  [[noreturn]] void fail(const std::string& reason) const;
  [[noreturn]] void failAt(const Vector6& y, const char* why, int bad_leg) const;

  std::string source_;
  Rus6Options options_;
  std::array<ChainJoint, 6> chain_;
  std::array<Leg, 6> legs_;
  double length_scale_ = 1.0;
  std::string platform_link_, base_link_;
};

/// Factory of the registry's "6-RUS" row. A file whose topology is a 6-RUS but whose geometry
/// does not fit the closed form becomes a NumericalModule with spherical cut joints (three
/// translations at each rod end), with a note.
SubmechanismPtr createRus6Module(const ModuleSpec& spec, const std::string& source_file);

}  // namespace spindle
