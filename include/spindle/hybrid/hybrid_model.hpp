#pragma once
/// @file hybrid_model.hpp
/// @brief A series-parallel hybrid robot: the spanning tree and its modules (book §7.3, ch. 18).

#include <string>
#include <vector>

#include "spindle/model/model.hpp"
#include "spindle/submechanisms/submechanism.hpp"

namespace spindle {

/// The composition of modules (book §7.3). The spanning tree's coordinates follow the
/// submechanism file: module after module, inside a module in the order of its
/// `jointnames_spanningtree` (modular graph enumeration). So q = (q_1, ..., q_s),
/// y = (y_1, ..., y_s), u = (u_1, ..., u_s), and G, g, G_u are block diagonal (eq. 7.61); they are
/// stored and used block by block.
///
/// Sizes: n = tree.nv spanning-tree DOF, m independent DOF, p actuators. A free flyer (a "3T+3R"
/// module) is one spindle free-flyer joint: 7 position and 6 velocity coordinates in q and in y.
struct HybridModel {
  Model tree;                            ///< spanning tree, coordinates in module order
  std::vector<SubmechanismPtr> modules;  ///< in file order
  ///@{
  std::vector<int> q_offset, v_offset;  ///< start of module i in tree q / v
  ///@}
  ///@{
  std::vector<int> y_offset, yd_offset;  ///< start of module i in y positions / velocities
  ///@}
  std::vector<int> u_offset;         ///< start of module i in u
  int nqy = 0;                       ///< number of independent position coordinates
  int m = 0;                         ///< independent DOF
  int p = 0;                         ///< actuators
  int loops = 0;                     ///< independent closed loops
  std::vector<std::string> y_names;  ///< one per independent velocity coordinate
  std::vector<std::string> u_names;  ///< actuated joints
  ///@{
  std::string urdf_file, submechanism_file;  ///< the files it was loaded from (for messages)
  ///@}
  std::vector<std::string> warnings;  ///< tree warnings and module/tree geometry mismatches

  /// Spanning-tree DOF n (= tree.nv; a free flyer counts 6).
  int n() const { return tree.nv; }
  /// Number of modules s.
  int moduleCount() const { return static_cast<int>(modules.size()); }
  /// Index of the module whose name or contextual name is this; throws ModelError otherwise.
  int moduleIndex(const std::string& name) const;
  /// Reference independent configuration y (size nqy) [rad, m]: every module at its reference (its
  /// URDF at q = 0), a free flyer at the world origin with identity orientation.
  VectorX neutralY() const;
};

/// Options of the hybrid loader.
struct HybridOptions {
  bool strict = false;  ///< warnings (implausible inertias, module/tree mismatch) become errors
  /// Where parallel modules read their geometry. The book (and HyRoDyn) read each module's own URDF
  /// (`file_path`); if that file disagrees with the spanning tree, the closure is computed on a
  /// different mechanism than the dynamics. By default such a module is built on the spanning tree
  /// instead, with a warning; `module_urdf_as_given` keeps the module URDF (HyRoDyn's behaviour).
  bool module_urdf_as_given = false;
};

/// Builds a hybrid model from a spanning-tree URDF and a submechanism file. Checks that every
/// movable URDF joint is in exactly one module, that every module joint exists in the URDF, that
/// the module order is a valid spanning-tree numbering, and builds each module (analytical ones read
/// their parameters from their module URDF). Throws ParseError / ModelError naming the file, the
/// module or joint and the reason.
HybridModel loadHybridModel(const std::string& urdf, const std::string& submechanisms,
                            const HybridOptions& options = {});
/// The same from a SMURF file naming both.
HybridModel loadSmurfModel(const std::string& smurf, const HybridOptions& options = {});

}  // namespace spindle
