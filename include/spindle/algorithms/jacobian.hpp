#pragma once
/// @file jacobian.hpp
/// @brief Frame Jacobians in body, space and world-aligned representation, and J̇q̇.

#include "spindle/algorithms/kinematics.hpp"

namespace spindle {

/// The 6×nv Jacobian of a frame (an index into Model::frames): frameVelocity(frame, ref) = J v,
/// rows (ω, v) [rad/s, m/s per unit of v] in the representation `ref` (Body: the frame's own
/// coordinates; Space and WorldAligned: world coordinates). Requires forwardKinematics(q) first.
/// Columns of joints that do not support the frame are zero. Writes into J (6×nv).
void frameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame ref, Eigen::Ref<Matrix6X> J);

/// J̇ q̇ of a frame in the given representation [rad/s², m/s²]: the frame acceleration for q̈ = 0
/// (for WorldAligned the classical acceleration of the frame origin, world coordinates). Runs
/// forwardKinematicsBias(q, v), so it overwrites data.oMi, data.v and data.a.
Motion frameJacobianTimeVariationTimesVelocity(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                               int frame, ReferenceFrame ref);

}  // namespace spindle
