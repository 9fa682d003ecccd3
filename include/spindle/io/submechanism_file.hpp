#pragma once
/// @file submechanism_file.hpp
/// @brief The submechanism description file (book §18.2, HyRoDyn YAML) and SMURF files.

#include <string>
#include <vector>

#include "spindle/spatial/types.hpp"

namespace spindle {

/// One constrained direction of a cut joint: a unit spatial vector (ω, v) in the cut-joint frame.
struct ConstraintAxis {
  std::string name;
  Vector6 axis = Vector6::Zero();
  double baumgarte = 1e-5;  ///< `baumgarte_stabilization_parameter` (HyRoDyn's default)
};

/// A cut joint of a NUMERICAL module (book §18.2.2): the joint that was removed from the tree to
/// open a loop, between a predecessor and a successor body (URDF link names).
struct LoopConstraintSpec {
  std::string cut_joint;
  std::string predecessor_body;
  std::string successor_body;
  std::vector<ConstraintAxis> axes;
};

/// One entry of `submechanisms:`.
struct ModuleSpec {
  std::string name;             ///< generic mechanism name, e.g. "lambda_mechanism"
  std::string type;             ///< type string as written, e.g. "rrPr", "1-RRPR", "NUMERICAL", "RR"
  std::string contextual_name;  ///< instance name, e.g. "left_knee_joint" (optional here)
  std::string file_path;        ///< module URDF, resolved relative to the YAML file ("" if none)
  std::vector<std::string> jointnames;  ///< all joints incl. fixed ones (optional, informative)
  std::vector<std::string> spanning_tree;  ///< q_i, in modular graph enumeration order
  std::vector<std::string> independent;    ///< y_i
  std::vector<std::string> active;         ///< u_i
  std::vector<LoopConstraintSpec> loop_constraints;  ///< NUMERICAL modules only
  bool redundant_actuation = false;  ///< `redundant_actuation: true` states why p > m is intended
  int line = 0;                      ///< line of the entry in the file, for messages

  /// "name" or "contextual_name (name)", for messages.
  std::string label() const;
};

/// True for the free-flyer label "3T+3R" (six 1-DOF joints X, Y, Z, RX, RY, RZ; no actuators).
bool isFreeFlyerModuleType(const std::string& type);

/// True for the labels of serial chains: a run of R/P letters with an optional count ("R", "RR",
/// "3R", "6R", "RRP", "P"), "serial" in any case, and "5R_overconstrained" (a public RH5 label).
/// Serial and free-flyer modules need no `file_path`; every other type is a parallel module.
bool isSerialModuleType(const std::string& type);

/// A parsed submechanism file.
struct SubmechanismFile {
  std::string path;  ///< the YAML file
  std::vector<ModuleSpec> modules;
};

/// Parses a submechanism YAML file in the book's templates (§18.2.1 analytical, §18.2.2 NUMERICAL
/// with `loop_constraints`) and in the form of the public models. Checks the file's own
/// consistency (required keys, list types, numbers, a joint listed in two modules, independent
/// and active joints that are not spanning-tree joints of their module, a missing `file_path` for
/// a parallel module). Consistency with the URDF is checked when the hybrid model is built.
/// Throws ParseError naming the file, the module and the reason.
SubmechanismFile loadSubmechanismFile(const std::string& path);
SubmechanismFile parseSubmechanismYaml(const std::string& yaml, const std::string& path);

/// A SMURF file (`modelname` and `files:`): the URDF and the submechanism file it names, as paths
/// resolved relative to the SMURF file. Throws ParseError if either is missing.
struct SmurfFile {
  std::string path;
  std::string model_name;
  std::string urdf;
  std::string submechanisms;
};
SmurfFile loadSmurf(const std::string& path);

}  // namespace spindle
