#pragma once
/// @file slider_crank.hpp
/// @brief The 3D slider-crank of book §7.1.5 (1-RSUP and 1-RSSP: crank, rod, slider), closed
/// analytically.

#include <array>
#include <string>
#include <vector>

#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// A crank (revolute, actuated and independent: y = u = φ) carries at its pin the first ball of a
/// connecting rod; the rod's far end is pinned to a slider (prismatic, passive) by a spherical cut
/// joint. The crank axis and the slider line may be skew: the mechanism is spatial.
///
/// Spanning tree (module coordinates in spec.spanning_tree order, found by topology):
/// - SU variant (n = 4): crank → rod_b1 → rod_b2 → rod, a universal joint at the crank pin (two
///   revolutes with a common origin);
/// - SS variant (n = 5): crank → rod_b1 → rod_b2 → rod_spin → rod, a ball joint at the pin as
///   three revolutes with a common origin, the third along the rod (pin → cut point at q = 0);
/// - the slider hangs from the crank's parent link. The cut point is the origin of the slider's
///   link (the ball centre), rigidly attached to the rod.
///
/// The rod's spin about its own axis (SS variant) is an idle DOF that no loop determines: the
/// module holds it at its reference value (q = 0, zero rows of G and g) and says so in notes().
///
/// Closed form: the slider position is the intersection of the sphere of radius L (rod length,
/// read from the URDF at q = 0) about the crank pin with the slider line; of its two roots the
/// branch through q = 0 is chosen at load. The pin joints follow from the rod direction
/// (Paden–Kahan subproblem 2), their rates from ω_rod × ρ = ρ̇ (two 2×2 normal-equation solves).
///
/// Assembly modes: the forward map is the identity (y = u), so assemblyModes(u) returns the one y;
/// the two assembly modes of the passive joints (the slider on either side of the pin) are given
/// by sliderPositions().
class SliderCrankModule final : public Submechanism {
 public:
  /// Loads spec.file_path; `source_file` names the submechanism file in messages. Throws
  /// ModelError (naming the URDF, the module and the reason) for a wrong joint count, type or
  /// topology, a ball whose axes do not share an origin, an SS spin axis not along the rod, or a
  /// reference configuration at the fold (rod normal to the slider line).
  SliderCrankModule(const ModuleSpec& spec, const std::string& source_file);

  std::string typeName() const override { return "3D-SLIDER-CRANK"; }
  /// The reference state (y = 0, q = 0) with G and G_u filled in.
  ModuleState createState() const override;
  /// Throws NumericalError where the rod cannot reach the slider line (rod too short for this
  /// crank angle) or is normal to it (the fold, where both slider roots meet).
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  /// y = u, then closure(u, 0).
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;
  /// The one y = u if the mechanism assembles there, empty otherwise.
  std::vector<VectorX> assemblyModes(ConstVectorRef u) const override;

  /// Both slider positions q_slider [m] for crank angle y [rad] (the roots of the sphere–line
  /// intersection), the branch of the reference configuration first; empty if the rod cannot
  /// reach the slider line. The two coincide at the fold.
  std::vector<double> sliderPositions(double y) const;

  /// The idle spin notes (SS variant) and whether the crank can make a full turn.
  std::vector<std::string> notes() const override { return notes_; }

  /// True for the SS variant (a ball of three revolutes at the pin, the spin held at 0).
  bool hasSpin() const { return i_spin_ >= 0; }
  /// True if the rod reaches the slider line at every crank angle (sampled at load).
  bool fullTurn() const { return full_turn_; }
  /// Rod length L: crank pin to cut point at q = 0 [m].
  double rodLength() const { return rod_length_; }
  /// Module coordinates (indices into q) of the crank, the two pin joints, the spin (−1 for the
  /// SU variant) and the slider.
  ///@{
  int crankIndex() const { return i_crank_; }
  int pinIndex(int k) const { return k == 0 ? i_b1_ : i_b2_; }
  int spinIndex() const { return i_spin_; }
  int sliderIndex() const { return i_slider_; }
  ///@}

 private:
  /// Slider root of the reference branch (Δ = discriminant); false if Δ ≤ the fold tolerance.
  bool sliderAt(double phi, Vector3& pin, double& d, double& delta) const;
  void closeAt(double phi, double phi_dot, ModuleState& s) const;
  [[noreturn]] void throwOutside(const std::string& what) const;

  std::string source_;
  Vector3 crank_axis_, crank_point_;  ///< a_c and a point C on it (world at q = 0) [m]
  Vector3 pin0_;                      ///< crank pin P₀ (common origin of the pin joints) [m]
  Vector3 ball0_;                     ///< cut point B₀ on the slider at q = 0 [m]
  Vector3 slider_axis_;               ///< unit slider direction e
  Vector3 a1_, a2_;                   ///< pin joint axes at q = 0 (world)
  double rod_length_ = 0.0;           ///< L [m]
  double branch_ = 1.0;               ///< σ: q_slider = w·e + σ √Δ on the reference branch
  double pin_branch_ = 1.0;           ///< Paden–Kahan branch through the reference pin angles
  int i_crank_ = 0, i_b1_ = 1, i_b2_ = 2, i_spin_ = -1, i_slider_ = 3;
  bool full_turn_ = true;
  std::vector<std::string> notes_;
};

/// Factory of the registry's "3D-SLIDER-CRANK" row.
SubmechanismPtr createSliderCrankModule(const ModuleSpec& spec, const std::string& source_file);

}  // namespace spindle
