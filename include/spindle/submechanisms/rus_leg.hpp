#pragma once
/// @file rus_leg.hpp
/// @brief The geometry of one R-U-S leg (rotary crank, universal joint, rod to a spherical joint on
/// the platform), shared by the 3-RUS and 6-RUS modules.

#include "spindle/model/joint.hpp"
#include "spindle/spatial/se3.hpp"

namespace spindle {

/// One R-U-S leg, resolved from the URDF at q = 0.
struct RusLeg {
  Vector3 p;                  ///< platform point p_i (rod end at q = 0), in the platform frame [m]
  Vector3 a;                  ///< crank joint origin a_i, in the base frame [m]
  Matrix3 R0;                 ///< crank joint frame in the base frame
  Vector3 a0;                 ///< crank axis in its joint frame
  SE3 X1;                     ///< U_i1 joint frame in the crank link frame (origin: the crank end)
  Vector3 a1;                 ///< U_i1 axis in its joint frame
  Matrix3 R12;                ///< U_i2 joint frame in the U_i1 link frame (same origin)
  Vector3 a2;                 ///< U_i2 axis in its joint frame
  Vector3 o;                  ///< rod end in the U_i2 link frame [m]
  double crank_branch = 1.0;  ///< which of the two crank solutions holds q = 0
  double u_branch = 1.0;      ///< which of the two U solutions holds q = 0
  JointLimits lim0;           ///< URDF limits of the crank
  JointLimits lim1;           ///< URDF limits of U_i1
  JointLimits lim2;           ///< URDF limits of U_i2
  int iR = -1;                ///< module coordinate (index into q) of the crank R_i
  int iU1 = -1;               ///< module coordinate of U_i1
  int iU2 = -1;               ///< module coordinate of U_i2
};

}  // namespace spindle
