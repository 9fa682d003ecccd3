#pragma once
/// @file urdf.hpp
/// @brief Building a Model from a URDF file (through urdfdom), with input validation.

#include <string>
#include <vector>

#include "spindle/model/model.hpp"

namespace spindle {

/// Options of the URDF loader.
struct UrdfOptions {
  /// Add a free-flyer joint between the world and the root link (named `floating_joint_name`).
  bool floating_base = false;
  /// Name of that joint in Model::joint_name (and of its coordinates, e.g. `floating_base_wx`).
  std::string floating_joint_name = "floating_base";
  /// Turn warnings about physically implausible data (zero or indefinite rotational inertia,
  /// inertias violating the triangle inequality, massless leaves on joints) into errors.
  bool strict = false;
  /// If not empty: number the movable joints in exactly this order (the modular graph enumeration
  /// of a submechanism file). Every movable joint must be listed once and every parent joint must
  /// come before its children; otherwise loading throws ModelError naming the joint.
  std::vector<std::string> joint_order;
};

/// Loads a URDF file. Throws ParseError for malformed or inconsistent files (naming the file, the
/// element and the reason) and ModelError for structures spindle does not support (planar joints).
/// Physically implausible data loads, with one entry per problem in Model::warnings, unless
/// `options.strict` is set. URDF units are SI already (m, rad, kg, kg m²); body frames are the
/// links' frames, and the coordinates follow docs/conventions.md.
Model loadUrdf(const std::string& path, const UrdfOptions& options = {});

/// Same as loadUrdf, from a string; `source_name` is used in messages.
Model loadUrdfString(const std::string& xml, const std::string& source_name = "<string>",
                     const UrdfOptions& options = {});

}  // namespace spindle
