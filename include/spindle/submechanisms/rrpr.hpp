#pragma once
/// @file rrpr.hpp
/// @brief The lambda mechanism 1-RRPR (book §3.4, Examples 7.1–7.3; HyRoDyn type "rrPr"), closed
/// analytically.

#include <array>
#include <string>
#include <vector>

#include "spindle/error.hpp"
#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// Thrown when a module URDF's revolute axes are not parallel: it is not a planar lambda.
class NonPlanarLambdaError : public ModelError {
 public:
  using ModelError::ModelError;
};

/// A planar four-bar with one prismatic joint: a crank (revolute, independent y = θ) and a
/// passive revolute φ hang from the same body; the linear actuator (prismatic, active u = d)
/// hangs from the passive body. The loop is closed by a revolute cut joint at the origin of the
/// actuator's child link at q = 0, a point rigidly attached to the crank link.
///
/// Everything is read from the module URDF (assembled at q = 0): with O the crank pivot, B the
/// passive pivot and P the cut point, the problem is the planar triangle O–B–P of book eqs.
/// 3.21–3.23 / 7.17–7.22, generalised to arbitrary axis signs, joint offsets and a prismatic line
/// that need not pass through B.
///
/// The cut joint's axis is taken as the passive axis: the loop closes when P and the actuator's
/// attachment point coincide in projection onto the plane normal to it (the two in-plane
/// translations of a NUMERICAL model of the same module). The published URDFs round their angles
/// to about 1e-5 rad, so the crank axis is only nearly parallel to the passive axis; the crank
/// point's path projected onto that plane is then an ellipse, p(θ) = c₀ + c₁ cos θ + c₂ sin θ,
/// and γ(y) is exact for it.
///
/// Module coordinates: y = θ [rad] (crank), u = d [m] (actuator stroke); crankIndex(),
/// passiveIndex() and actuatorIndex() locate the three joints in q (spec.spanning_tree order).
class RrprModule final : public Submechanism {
 public:
  /// The module geometry in the plane normal to the passive axis, origin at B, fixed frame
  /// (u₁ towards P at q = 0, u₂ = a_B × u₁; a positive φ turns u₁ towards u₂).
  struct PlanarGeometry {
    ///@{
    Eigen::Vector2d c0, c1, c2;  ///< crank point: p(θ) = c₀ + c₁ cos θ + c₂ sin θ  (P − B) [m]
    ///@}
    /// Actuator attachment point on the passive body at φ = 0: w(d) = (σ + ε d) ê + h n̂, with ê
    /// the in-plane unit direction of the prismatic axis and n̂ = a_B × ê.
    Eigen::Vector2d e_hat;
    double sigma = 0.0;         ///< distance along the prismatic line from the foot of B to P at d = 0 [m]
    double h = 0.0;             ///< offset of the prismatic line from B [m] (zero in the book and in RH5)
    double eps = 1.0;           ///< in-plane part of the unit prismatic axis (1 for an exact lambda)
    double mode = 1.0;          ///< sign of σ + ε d: the side of B the cut point stays on (from q = 0)
    double length_scale = 1.0;  ///< for relative tolerances [m]
  };

  /// Loads spec.file_path; `source_file` names the submechanism file in messages. Throws
  /// ModelError (naming the URDF, the module and the reason) for a wrong joint count or role, a
  /// wrong topology, non-parallel revolute axes, a prismatic axis not normal to them, or a
  /// degenerate triangle.
  RrprModule(const ModuleSpec& spec, const std::string& source_file);

  std::string typeName() const override { return "1-RRPR"; }
  /// The reference state (y = 0, q = 0) with G and G_u filled in.
  ModuleState createState() const override;
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;

  /// All crank angles y [rad] (size 1 each) that give the actuator value u [m]: both assembly modes, the
  /// one of the reference configuration first, angles in [−π, π]. Empty if u is outside the
  /// workspace; the two entries coincide at the collinear (singular) configuration.
  std::vector<VectorX> solutions(ConstVectorRef u) const;
  /// solutions as the interface's assembly modes.
  std::vector<VectorX> assemblyModes(ConstVectorRef u) const override { return solutions(u); }

  /// Set when the URDF's axes are parallel (normal) only to within its rounding.
  std::vector<std::string> notes() const override { return notes_; }

  /// The planar geometry read from the module URDF.
  const PlanarGeometry& geometry() const { return geo_; }
  /// Module coordinates (indices into q) of the crank, the passive revolute and the actuator.
  ///@{
  int crankIndex() const { return i_crank_; }
  int passiveIndex() const { return i_passive_; }
  int actuatorIndex() const { return i_act_; }
  ///@}

 private:
  enum class Reach { Inside, BeyondTriangle, ThroughPivot, NotFinite };
  /// Both crank angles for actuator value u (reference mode first) and sin α, where α is half
  /// the angle between them; writes nothing unless the result is Inside.
  Reach crankAngles(double u, std::array<double, 2>& theta, double& sin_alpha) const;
  /// Writes γ(θ), G and g = Ġ θ̇ into s; throws (leaving s untouched) if the triangle collapses.
  void closeAt(double theta, double theta_dot, ModuleState& s) const;
  [[noreturn]] void throwOutside(const std::string& what) const;
  [[noreturn]] void throwForActuator(double u, const char* why) const;

  std::string source_;
  PlanarGeometry geo_;
  int i_crank_ = 0, i_passive_ = 1, i_act_ = 2;
  double ref_branch_ = 1.0;  ///< sign of ±α in θ = ψ ± α that holds the reference configuration
  std::vector<std::string> notes_;
};

/// Factory of the registry's "1-RRPR" row.
/// The analytical module; if the module URDF's axes are not parallel (a published file that is
/// not a planar lambda, e.g. arc-opt-wbc's LLHip3.urdf), the module is closed numerically instead,
/// with the lambda's cut joint (a revolute at the piston end: the two translations normal to the
/// passive axis), and a note says so.
SubmechanismPtr createRrprModule(const ModuleSpec& spec, const std::string& source_file);

}  // namespace spindle
