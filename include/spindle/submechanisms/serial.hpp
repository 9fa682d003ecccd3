#pragma once
/// @file serial.hpp
/// @brief Modules without loops: serial chains (γ = identity) and the free flyer.

#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// A serial chain: q = y up to the order of the lists, G a permutation, g = 0 (book eq. 7.45).
class SerialModule final : public Submechanism {
 public:
  /// From the spec's lists alone (no URDF): every spanning-tree joint must be independent.
  /// `source_file` names the submechanism file in messages. Throws ModelError otherwise.
  explicit SerialModule(const ModuleSpec& spec, const std::string& source_file = "");
  bool isSerial() const override { return true; }
  std::string typeName() const override { return "serial"; }
  ModuleState createState() const override;
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;
  /// The one solution y = u when every independent joint is actuated; otherwise ModelError (the
  /// unactuated joints are not determined by u).
  std::vector<VectorX> assemblyModes(ConstVectorRef u) const override;

 private:
  std::vector<int> q_of_y_;  ///< for each independent coordinate, its index in q
};

/// The free-flyer module of a floating base ("3T+3R"): one spindle free-flyer joint with
/// q = y = (x, y, z, qx, qy, qz, qw) and velocities the body twist (ω, v); no actuators.
class FreeFlyerModule final : public Submechanism {
 public:
  /// From the spec alone; throws ModelError if it lists actuated joints.
  explicit FreeFlyerModule(const ModuleSpec& spec);
  bool isSerial() const override { return true; }
  std::string typeName() const override { return "free-flyer"; }
  ModuleState createState() const override;
  void closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const override;
  void independentFromActuated(ConstVectorRef u, ModuleState& s) const override;
};

}  // namespace spindle
