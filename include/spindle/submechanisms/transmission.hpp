#pragma once
/// @file transmission.hpp
/// @brief A linear coupling of joints (HyRoDyn type "TRANSMISSION"): q = G y + offset (book
/// eq. 14.1), read from the module URDF.

#include <string>
#include <vector>

#include <Eigen/QR>

#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// Every spanning-tree joint of the module is an independent joint (its row of G is a unit row)
/// or depends linearly on the independent joints. The dependence is read from the module URDF,
/// in either form (the first is HyRoDyn's MultiJointLinearTransmission):
///
/// @code{.xml}
///   <transmission name="...">
///     <joint name="Act1">
///       <depends_on joint="Roll" multiplier="1.0" offset="0"/>
///       <depends_on joint="Pitch" multiplier="1.0" offset="0"/>
///     </joint>
///   </transmission>
/// @endcode
///
/// giving q_Act1 = Σ multiplier · q_dep + Σ offset, or a URDF mimic tag on the dependent joint
/// (`<mimic joint="Roll" multiplier="m" offset="o"/>`: q = m q_Roll + o). A joint named in both
/// takes the transmission. Every joint a dependent joint depends on must be independent.
///
/// G is constant and g = 0. u is a selection of q: u = G_u y + offset_u, so the forward map is
/// y = G_u⁺ (u − offset_u), exact for a square G_u, the least-squares solution for p > m. G_u must
/// have full column rank (the actuators determine y).
///
/// The module has no closed kinematic loop of its own (it is a gear or cable coupling), so it
/// counts 0 loops: that is what the full RH5 count of the book's Table 18.1 (c = 14: two ankles,
/// four lambdas, the torso and two wrists) implies for its head.
class TransmissionModule final : public Submechanism {
 public:
  /// Reads spec.file_path; `source_file` names the submechanism file in messages. Throws
  /// ParseError / ModelError naming the URDF, the module and the reason.
  TransmissionModule(const ModuleSpec& spec, const std::string& source_file);

  std::string typeName() const override { return "TRANSMISSION"; }
  /// y = 0, q = offset.
  ModuleState createState() const override;
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;
  /// The one solution of the linear coupling, y = G_u⁺ (u − u₀).
  std::vector<VectorX> assemblyModes(ConstVectorRef u) const override;
  std::vector<std::string> notes() const override { return notes_; }

  /// ∂q/∂y (n×m), constant.
  const MatrixX& jacobian() const { return G_; }
  /// q at y = 0 (n) [rad, m].
  const VectorX& offset() const { return offset_; }

 private:
  [[noreturn]] void fail(const std::string& reason) const;

  std::string source_;
  MatrixX G_;
  VectorX offset_;
  MatrixX Gu_pinv_;   ///< G_u⁺ (m×p)
  VectorX offset_u_;  ///< Q offset (p)
  std::vector<std::string> notes_;
};

/// Factory of the registry's "TRANSMISSION" row.
SubmechanismPtr createTransmissionModule(const ModuleSpec& spec, const std::string& source_file);

}  // namespace spindle
