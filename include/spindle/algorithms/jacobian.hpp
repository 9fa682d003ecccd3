#pragma once
/// @file jacobian.hpp
/// @brief Frame Jacobians in body, space and world-aligned representation, and J̇q̇.

#include "spindle/algorithms/kinematics.hpp"

namespace spindle {

/// The 6×nv Jacobian of a frame: frameVelocity(frame, ref) = J v. Requires forwardKinematics(q)
/// first. Columns of joints that do not support the frame are zero. Writes into J (6×nv).
void frameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame ref, Eigen::Ref<Matrix6X> J);

/// J̇ q̇ of a frame in the given representation: the frame acceleration for q̈ = 0 (for
/// WorldAligned the classical acceleration of the frame origin). Runs forwardKinematics(q, v, 0),
/// so it overwrites data.v and data.a.
Motion frameJacobianTimeVariationTimesVelocity(const Model& model, Data& data, ConstVectorRef q,
                                               ConstVectorRef v, int frame, ReferenceFrame ref);

}  // namespace spindle
