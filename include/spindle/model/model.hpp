#pragma once
/// @file model.hpp
/// @brief The constant description of a tree-type multibody system (book chapter 6).

#include <optional>
#include <string>
#include <vector>

#include "spindle/model/joint.hpp"
#include "spindle/spatial/inertia.hpp"

namespace spindle {

/// A named frame rigidly attached to a body: every URDF link (including those merged through
/// fixed joints) is a frame, so that it stays addressable by name.
struct Frame {
  std::string name;  ///< URDF link name
  int body = 0;      ///< index of the tree body it is attached to (0 = root)
  SE3 placement;     ///< ᵇT_f: pose of the frame in the body frame
};

/// A tree-type multibody system, built once (by a loader) and then constant.
///
/// Bodies are numbered 0..nbodies-1 in the regular numbering of book §6.1.1: body 0 is the fixed
/// world. For a fixed base the URDF root link is welded to it (its frame is the world frame); with
/// a floating base the root link is body 1, carried by a free-flyer joint. Every other body i is
/// attached to its parent λ(i) < i by tree joint i. The frame of body i is the
/// URDF frame of its link (the child frame of the joint). Joint i's position coordinates are
/// q[idx_q[i] .. idx_q[i]+nq_i), its velocity coordinates v[idx_v[i] .. idx_v[i]+nv_i).
/// Coordinates follow the URDF's document order of the movable joints wherever that order
/// lists parents before children (the usual case); otherwise the earliest such joint comes first.
struct Model {
  std::string name;         ///< URDF robot name
  std::string source_file;  ///< file it was loaded from (for messages)

  int nq = 0;       ///< number of position coordinates
  int nv = 0;       ///< number of velocity coordinates (= DOF)
  int nbodies = 1;  ///< number of bodies including the root

  // Per body. Entry 0 is the world: no joint (nq_i = nv_i = 0), no inertia.
  std::vector<int> parent;                 ///< λ(i); parent[0] = -1
  std::vector<std::vector<int>> children;  ///< μ(i)
  std::vector<std::vector<int>> support;   ///< κ(i): the tree joints from the root to i, in order
  std::vector<JointType> joint_type;       ///< kind of tree joint i (entry 0 unused)
  /// Per body: number of position / velocity coordinates of joint i, and where they start in q / v.
  ///@{
  std::vector<int> joint_nq, joint_nv, idx_q, idx_v;
  ///@}
  std::vector<Vector3> axis;            ///< unit joint axis in the joint (= child body) frame
  std::vector<SE3> joint_placement;     ///< ᵖT_j: joint frame in the parent body frame at q = 0 [m]
  std::vector<Inertia> inertia;         ///< body inertia in the body frame, fixed children folded in [kg, kg m, kg m²]
  std::vector<std::string> body_name;   ///< URDF link name of the body
  std::vector<std::string> joint_name;  ///< URDF joint name (root: "" or the floating joint's)
  std::vector<JointLimits> limits;      ///< URDF limits of joint i (1-DOF joints)

  /// Rotor (reflected) inertia per velocity coordinate [kg m² or kg], added to the diagonal of
  /// M as MuJoCo's `armature` does. URDF has no such field: loaders leave it zero; set it for
  /// geared actuators, or to keep M regular where a published tree has massless joints.
  VectorX armature;

  bool floating_base = false;         ///< body 1 (the URDF root link) hangs from a free-flyer joint
  std::vector<Frame> frames;          ///< one per URDF link, in document order
  std::vector<Mimic> mimics;          ///< mimic tags of the URDF (not enforced by tree algorithms)
  std::vector<std::string> warnings;  ///< physically implausible data accepted at load

  Vector3 gravity{0.0, 0.0, -9.81};  ///< gravity in the world frame [m/s²]

  /// Index of the body whose link has this name; throws ModelError if there is none.
  int bodyIndex(const std::string& link) const;
  /// Index of the body moved by the joint with this name; throws ModelError if there is none.
  int jointIndex(const std::string& joint) const;
  /// Index in `frames` of the frame with this name; throws ModelError if there is none.
  int frameIndex(const std::string& frame) const;
  /// Index in `frames` of the frame with this name, or nullopt if there is none.
  std::optional<int> findFrame(const std::string& frame) const;

  /// Total mass [kg].
  double mass() const;
  /// The neutral configuration q (size nq): zeros, identity quaternion for a free flyer.
  VectorX neutral() const;
  /// Names of the velocity coordinates, in order: the joint names; a free flyer contributes six
  /// entries `<joint>_wx` … `<joint>_vz` (its body twist).
  std::vector<std::string> velocityNames() const;

  /// Rebuilds children, support, idx_q, idx_v, nq, nv from parent and joint_type.
  /// Loaders call this once; it checks the regular numbering (λ(i) < i).
  void finalize();
};

}  // namespace spindle
