#pragma once
/// @file platform_chain.hpp
/// @brief The chain of six passive joints that carries the platform of a Stewart–Gough module
/// (6-UPS, 6-RUS) in its spanning tree: its coordinates are the module's independent y.

#include "spindle/spatial/se3.hpp"

namespace spindle {

/// One joint of the platform chain (base outward), resolved from the URDF.
struct PlatformJoint {
  SE3 X;                   ///< joint placement in the parent link frame
  Vector3 axis;            ///< joint axis in the joint frame
  bool prismatic = false;  ///< prismatic (else revolute)
  int coord = -1;          ///< module coordinate (index into q)
  int yi = -1;             ///< position in y (spec.independent order)
};

}  // namespace spindle
