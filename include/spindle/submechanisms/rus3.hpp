#pragma once
/// @file rus3.hpp
/// @brief The 3-RUS orientation mechanism (three rotary-actuated R-U-S legs around a passive
/// central spherical joint), closed analytically.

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

/// Options of the 3-RUS module.
struct Rus3Options {
  double tolerance = 1e-13;  ///< of the forward map u → y, on ‖u − IK(y)‖∞ [rad]
  int max_iterations = 50;   ///< Newton steps of independentFromActuated
  /// forwardSolutions: seeds per angle over (−π, π]³ (n³ Newton runs; 16 → 4096).
  int seed_grid = 16;
  /// Poses whose leg joints (crank and U angles) leave their URDF limits are outside the
  /// workspace. The NUMERICAL module does not check limits; the central joints are never checked.
  bool enforce_leg_limits = true;
};

/// The platform hangs from the module's base link through a chain of three independent revolutes
/// (the passive central spherical joint: for a ball joint their axes meet at its centre, which the
/// closed form does not need), so it only turns. Three legs R-U-S join the base to the platform.
/// Leg i: the actuated crank R_i (a revolute on the base link), the U at the crank end c_i (two
/// revolutes U_i1, U_i2 with a common origin, the first on the crank link), a rod of fixed length,
/// and the rod end k_i (the origin of the one link fixed to the U_i2 link) pinned to the platform
/// point p_i by a spherical cut joint (not in the tree), where k_i is at the URDF's q = 0.
/// y = the three central angles in spec.independent order, u = the three crank angles (zero at
/// q = 0). The rotary-actuated, orientation-only counterpart of the 6-RUS (Rus6Module).
///
/// Inverse kinematics y → u (closed form, per leg): k_i = T(y) p_i; the crank angle θ puts the
/// crank end on the sphere of radius L_i (the rod) about k_i: P cos θ + Q sin θ = R, solved by
/// atan2 and acos; of the two roots the one of q = 0 (fixed per leg at construction, so γ is one
/// continuous branch); then the U angles point the rod at k_i − c_i (Paden–Kahan subproblem 2,
/// the branch of q = 0). G and g from each leg's 3×3 Jacobian [w₀ × (k − a), w₁ × r, w₂ × r]
/// (r = k − c), inverted in closed form, as the 6-RUS. Allocation-free.
///
/// Forward kinematics u → y: damped Newton on the IK from the previous y (s.y): the assembly
/// mode continuous with the previous configuration. forwardSolutions / assemblyModes return every
/// real solution found by Newton from an n × n × n grid of seeds over (−π, π]³ (Options::
/// seed_grid, default 16: 4096 runs, seeds 22.5° apart; a seed outside the workspace is dropped,
/// not moved), roots within 1e-8 in platform orientation merged (the chain's two Euler-angle
/// solutions of one orientation are one mode; the y nearer 0 is returned). Completeness is by
/// dense seeding, not proven: a mode whose basin of attraction inside the workspace falls between
/// the seeds is missed (the tests compare 16³ and 24³ seeds). Only solutions with every leg on its
/// q = 0 branches count (γ is defined there); with enforce_leg_limits, only those inside the
/// URDF's leg limits.
class Rus3Module final : public Submechanism {
 public:
  /// One R-U-S leg, resolved from the URDF at q = 0.
  using Leg = RusLeg;

  /// One joint of the central chain (base outward), resolved from the URDF.
  using ChainJoint = PlatformJoint;

  /// Loads spec.file_path (the module URDF or a spanning tree containing the module);
  /// `source_file` names the submechanism file in messages. Throws ModelError (naming the URDF,
  /// the module and the reason) if the tree is not a 3-RUS; NotClosedForm (a ModelError) if its
  /// topology is one but the geometry does not fit the closed form (createRus3Module then closes
  /// it numerically).
  Rus3Module(const ModuleSpec& spec, const std::string& source_file, const Rus3Options& options = {});

  /// The topology is a 3-RUS but the closed form does not apply (U revolutes that do not share an
  /// origin, parallel U axes, a crank or U singular at the reference configuration).
  class NotClosedForm : public ModelError {
   public:
    using ModelError::ModelError;
  };

  std::string typeName() const override { return "3-RUS"; }
  /// The reference state y = 0 with q = γ(0) = 0, G and G_u.
  ModuleState createState() const override;
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  /// Damped Newton on the closed-form IK, y ← y + A⁻¹(u − IK(y)), from s.y.
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;
  /// forwardSolutions as the interface's assembly modes.
  std::vector<VectorX> assemblyModes(ConstVectorRef u) const override;

  /// IK: the crank angles u [rad] for y [rad] (spec.independent order). Throws NumericalError
  /// outside the workspace.
  Vector3 actuated(const Vector3& y) const;
  /// The actuator Jacobian A = ∂u/∂y (3×3, u̇ = A ẏ) at y.
  Matrix3 actuatorJacobian(const Vector3& y) const;
  /// Inverse condition number σ_min/σ_max of A at y (0 at an actuation singularity, 1 at best).
  double inverseConditionNumber(const Vector3& y) const;
  /// The platform pose T(y) in the base frame (its origin fixed when the central axes meet there).
  SE3 platformPose(const Vector3& y) const;
  /// All real solutions y ∈ (−π, π]³ [rad] of IK(y) = u [rad] found from an n³ seed grid (n =
  /// `seed_grid`, or Options::seed_grid if ≤ 0), one per platform orientation, sorted by the
  /// distance from y = 0 (see the class comment for what "all" means). Empty if there is none.
  std::vector<Vector3> forwardSolutions(const Vector3& u, int seed_grid = 0) const;

  /// Leg i (0..2: the leg of spec.active[i]).
  const Leg& leg(int i) const { return legs_[static_cast<std::size_t>(i)]; }
  /// Joint k of the central chain, k = 0 at the base.
  const ChainJoint& chainJoint(int k) const { return chain_[static_cast<std::size_t>(k)]; }
  /// Platform link name (the link of the last chain joint).
  const std::string& platformLink() const { return platform_link_; }
  /// Base link name (the parent of the first chain joint and of every crank).
  const std::string& baseLink() const { return base_link_; }

 private:
  struct Pose;
  Pose pose(const Vector3& y) const;
  /// u (and A if not null) at y; nullptr, or why y is outside the workspace (and the leg, if one).
  const char* evaluateActuators(const Vector3& y, Vector3& u, Matrix3* A, int* bad_leg = nullptr) const;
  void closeAt(const Vector3& y, const Vector3& yd, ModuleState& s) const;
  [[noreturn]] void fail(const std::string& reason) const;
  [[noreturn]] void failAt(const Vector3& y, const char* why, int bad_leg) const;

  std::string source_;
  Rus3Options options_;
  std::array<ChainJoint, 3> chain_;
  std::array<Leg, 3> legs_;
  double length_scale_ = 1.0;
  std::string platform_link_, base_link_;
};

/// Factory of the registry's "3-RUS" row. A file whose topology is a 3-RUS but whose geometry
/// does not fit the closed form becomes a NumericalModule with spherical cut joints (three
/// translations at each rod end), with a note.
SubmechanismPtr createRus3Module(const ModuleSpec& spec, const std::string& source_file);

}  // namespace spindle
