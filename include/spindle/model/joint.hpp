#pragma once
/// @file joint.hpp
/// @brief Joint kinds of the spanning tree and their motion subspaces.

#include <limits>
#include <string>

#include "spindle/spatial/se3.hpp"

namespace spindle {

/// The kinds of joints a tree body can hang from. Fixed URDF joints never become tree joints:
/// they are folded into their parent body and survive as frames (see Model::frames).
enum class JointType {
  Revolute,   ///< 1 DOF rotation about `axis` [rad]; URDF revolute and continuous
  Prismatic,  ///< 1 DOF translation along `axis` [m]
  Floating,   ///< free flyer: q = (x, y, z, qx, qy, qz, qw) (position in the parent frame, unit
              ///< quaternion), v = body twist (ω, v) in the child frame; nq = 7, nv = 6
};

/// Number of position coordinates of a joint kind.
inline int jointNq(JointType t) { return t == JointType::Floating ? 7 : 1; }
/// Number of velocity coordinates of a joint kind.
inline int jointNv(JointType t) { return t == JointType::Floating ? 6 : 1; }
/// Lower-case name of a joint kind for messages: "revolute", "prismatic" or "floating".
const char* jointTypeName(JointType t);

/// Limits of a 1-DOF joint as given in the URDF. Absent limits are ±infinity.
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();    ///< [rad] or [m]
  double upper = std::numeric_limits<double>::infinity();     ///< [rad] or [m]
  double velocity = std::numeric_limits<double>::infinity();  ///< [rad/s] or [m/s]
  double effort = std::numeric_limits<double>::infinity();    ///< [N m] or [N]
};

/// A URDF `<mimic>` tag, kept for the transmission modules of later layers:
/// q_joint = multiplier * q_source + offset.
struct Mimic {
  std::string joint;        ///< the joint that carries the tag (the follower)
  std::string source;       ///< the joint it follows (the tag's `joint` attribute)
  double multiplier = 1.0;  ///< change of q_joint per unit of q_source
  double offset = 0.0;      ///< [rad] or [m], in the unit of q_joint
};

}  // namespace spindle
