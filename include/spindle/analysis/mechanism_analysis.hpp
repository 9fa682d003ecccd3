#pragma once
/// @file mechanism_analysis.hpp
/// @brief The geometric analysis a kinematician runs on one parallel module (book ch. 3–4):
/// actuator Jacobian and dexterity, actuation singularities and the distance to them, the range of
/// the independent joints that the actuators' strokes allow, and the velocity and force
/// transmission from actuator limits to the independent joints (book Tables 4.3, 4.5).

#include <limits>
#include <vector>

#include "spindle/hybrid/hybrid_model.hpp"
#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// Limits of a module's actuators, in spec().active order (p entries each). Absent limits are
/// ±infinity.
struct ActuatorLimits {
  VectorX lower;  ///< lowest actuator coordinate u [m or rad]
  VectorX upper;  ///< highest actuator coordinate u [m or rad]
  VectorX speed;  ///< largest |u̇| [m/s or rad/s]
  VectorX force;  ///< largest |τ_u| [N or N m]
};

/// The limits of module `module_index`'s actuators as the spanning tree's URDF gives them
/// (`<limit lower upper velocity effort>` of each active joint; an effort or velocity of 0, the
/// URDF convention for "not given", reads as infinity). Throws ModelError for a bad index.
ActuatorLimits actuatorLimits(const HybridModel& model, int module_index);

/// A closed interval [lower, upper] of a line parameter.
struct Interval {
  double lower = 0.0;  ///< lower end
  double upper = 0.0;  ///< upper end
};

/// The velocity and force transmission of a module at one configuration.
struct Transmission {
  /// ∂u/∂y = G_u, p×m [m/rad or 1]: u̇ = A ẏ and, by the power balance (book eq. 4.16),
  /// τ_y = Aᵀ τ_u. The book's inverse kinematic Jacobian.
  MatrixX A;
  /// ∂y/∂u, m×p: A⁻¹ for p = m (the book's J, eq. 4.15), the least-squares pseudo-inverse
  /// otherwise. Empty at an actuation singularity.
  MatrixX J;
  /// Dexterity c = σ_min/σ_max of A (= that of J, book §4.2): 1 is isotropic, 0 singular.
  double inverse_condition = 0.0;
  /// det A for p = m (its sign changes across an actuation singularity); 0 otherwise.
  double determinant = 0.0;
};

/// The geometric analysis of one module on the independent coordinates y. Every query closes the
/// module at rest (ẏ = 0) at the given y; a y outside the workspace throws NumericalError (from the
/// module, naming it). An object holds one ModuleState: use it from one thread at a time.
///
/// Directions e are in the module's independent velocity coordinates (m entries, normalised here);
/// a line y0 + t e is meant in the position coordinates, so these queries need nqy = m (every
/// parallel module; not a free flyer).
class MechanismAnalysis {
 public:
  /// The analysis of `module`. Throws ModelError if nqy ≠ m.
  explicit MechanismAnalysis(SubmechanismPtr module);

  /// The module analysed.
  const Submechanism& module() const { return *module_; }

  /// A, J, c and det A at y.
  Transmission transmission(ConstVectorRef y) const;
  /// The actuator coordinates u [m or rad] at y.
  VectorX actuated(ConstVectorRef y) const;

  /// The largest speed s of the motion ẏ = s e that keeps every |u̇_i| ≤ speed_i:
  /// s = min_i speed_i / |(A e)_i| (book eqs. 4.18, 4.19) [rad/s or m/s]. Infinity if e moves
  /// no actuator.
  double maxSpeed(ConstVectorRef y, ConstVectorRef direction, const ActuatorLimits& limits) const;
  /// The largest effort s of τ_y = s e that the actuators hold with every |τ_u,i| ≤ force_i:
  /// τ_u = Jᵀ τ_y, s = min_i force_i / |(Jᵀ e)_i| (book eqs. 4.20, 4.21) [N m or N]. Needs p = m
  /// (with redundant actuation the split of τ_y among actuators is a choice). Throws
  /// NumericalError at an actuation singularity.
  double maxEffort(ConstVectorRef y, ConstVectorRef direction, const ActuatorLimits& limits) const;

  /// The actuation singularities (det A = 0) on the segment y0 + t e, t ∈ [t0, t1]: each sign
  /// change of det A between `samples` equal steps, refined by bisection to 1e-12. Samples where
  /// the module cannot be closed are skipped (no sign change is looked for across them). Needs
  /// p = m. Sorted by t.
  std::vector<double> singularitiesAlong(ConstVectorRef y0, ConstVectorRef direction, double t0, double t1,
                                         int samples = 2000) const;
  /// The distance from y0 to the nearest actuation singularity within `reach`, searched along
  /// `directions` unit directions (m = 1: ±1; m = 2: that many on the circle; m ≥ 3: ±e_i and
  /// ±(e_i ± e_j)/√2), infinity if none is found. Sampled directions make it an upper bound of the
  /// true distance.
  double distanceToSingularity(ConstVectorRef y0, double reach, int directions = 72) const;

  /// The range of t for which y0 + t e, t ∈ [−reach, reach], stays feasible: the module closes,
  /// every u_i is within [lower_i, upper_i] and det A keeps its sign at y0 (no singularity is
  /// crossed). The largest such interval containing 0, each end found on `samples` steps and
  /// refined by bisection to 1e-12. Throws NumericalError if y0 itself is infeasible.
  Interval feasibleInterval(ConstVectorRef y0, ConstVectorRef direction, const ActuatorLimits& limits, double reach,
                            int samples = 2000) const;

 private:
  /// Closes at y; false (and no throw) if the module cannot be closed there.
  bool tryClose(ConstVectorRef y) const;
  /// det A at y0 + t e, or nullopt-like NaN if the closure fails there.
  double determinantAt(ConstVectorRef y0, const VectorX& e, double t) const;
  /// y0 + t e is feasible (closes, strokes within limits, det A of the sign `sign`).
  bool feasibleAt(ConstVectorRef y0, const VectorX& e, double t, const ActuatorLimits& limits, double sign) const;
  VectorX unitDirection(ConstVectorRef direction) const;
  VectorX actuatorsOfState() const;

  SubmechanismPtr module_;
  mutable ModuleState state_;
  mutable VectorX y_;
};

}  // namespace spindle
