#pragma once
/// @file submechanism_file.hpp
/// @brief The submechanism description file (book §18.2, HyRoDyn YAML) and SMURF files.

#include <string>
#include <vector>

#include "spindle/spatial/types.hpp"

namespace spindle {

/// One constrained direction of a cut joint: a spatial vector (ω, v) in the cut-joint frame,
/// either purely rotational or purely translational (NumericalModule normalises it).
struct ConstraintAxis {
  std::string name;                ///< the entry's `name` ("" if none), for messages
  Vector6 axis = Vector6::Zero();  ///< `axis: [wx, wy, wz, vx, vy, vz]`, nonzero
  /// `baumgarte_stabilization_parameter` α [1/s] (HyRoDyn's default). The implicit-constraint
  /// dynamics (implicit_dynamics.hpp) uses it for this row; the loop closures solve the constraints
  /// at position level and do not.
  double baumgarte = 1e-5;
};

/// A cut joint of a NUMERICAL module (book §18.2.2): the joint that was removed from the tree to
/// open a loop, between a predecessor and a successor body (URDF link names).
struct LoopConstraintSpec {
  std::string cut_joint;             ///< name of the removed joint (for messages)
  std::string predecessor_body;      ///< URDF link whose frame is the cut-joint frame
  std::string successor_body;        ///< URDF link on the other side of the cut
  std::vector<ConstraintAxis> axes;  ///< the constrained directions, in the cut-joint frame
};

/// One entry of `submechanisms:`.
struct ModuleSpec {
  std::string name;                        ///< generic mechanism name, e.g. "lambda_mechanism"
  std::string type;                        ///< type string as written, e.g. "rrPr", "1-RRPR", "NUMERICAL", "RR"
  std::string contextual_name;             ///< instance name, e.g. "left_knee_joint" (optional here)
  std::string file_path;                   ///< module URDF, resolved relative to the YAML file ("" if none)
  std::vector<std::string> jointnames;     ///< all joints incl. fixed ones (optional, informative)
  std::vector<std::string> spanning_tree;  ///< q_i, in modular graph enumeration order
  std::vector<std::string> independent;    ///< y_i
  std::vector<std::string> active;         ///< u_i
  std::vector<LoopConstraintSpec> loop_constraints;  ///< NUMERICAL modules only
  bool redundant_actuation = false;                  ///< `redundant_actuation: true` states why p > m is intended
  int line = 0;                                      ///< line of the entry in the file, for messages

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
  std::string path;                 ///< the YAML file
  std::vector<ModuleSpec> modules;  ///< the entries of `submechanisms:`, in file order
};

/// Parses a submechanism YAML file in the book's templates (§18.2.1 analytical, §18.2.2 NUMERICAL
/// with `loop_constraints`) and in the form of the public models. Checks the file's own
/// consistency (required keys, list types, numbers, a joint listed in two modules, independent
/// and active joints that are not spanning-tree joints of their module, a missing `file_path` for
/// a parallel module other than NUMERICAL). Consistency with the URDF is checked when the hybrid
/// model is built. Throws ParseError naming the file, the module and the reason.
SubmechanismFile loadSubmechanismFile(const std::string& path);
/// Same as loadSubmechanismFile, from the YAML text; `path` names the file in messages and is
/// where `file_path` entries are resolved from.
SubmechanismFile parseSubmechanismYaml(const std::string& yaml, const std::string& path);

/// A SMURF file (`modelname` and `files:`): the URDF and the submechanism file it names, as paths
/// resolved relative to the SMURF file. Throws ParseError if either is missing.
struct SmurfFile {
  std::string path;           ///< the SMURF file
  std::string model_name;     ///< its `modelname` ("" if absent)
  std::string urdf;           ///< the listed `.urdf` file, resolved
  std::string submechanisms;  ///< the listed YAML file with a `submechanisms` key, resolved
};
/// Reads a SMURF file and checks that the files it lists exist. Throws ParseError naming the file.
SmurfFile loadSmurf(const std::string& path);
/// Same as loadSmurf, from the SMURF file's text; `path` names the file in messages and is where
/// the listed files are resolved from (they are still read from disk).
SmurfFile parseSmurfYaml(const std::string& yaml, const std::string& path);

}  // namespace spindle
