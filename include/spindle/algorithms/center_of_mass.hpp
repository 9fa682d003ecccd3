#pragma once
/// @file center_of_mass.hpp
/// @brief Centre of mass of the whole system, its velocity and Jacobian, in the world frame.

#include "spindle/algorithms/configuration.hpp"
#include "spindle/model/data.hpp"

namespace spindle {

/// Centre of mass of the whole system in the world frame [m] at q, into data.com (returned).
/// Runs forwardKinematics(q).
const Vector3& centerOfMass(const Model& model, Data& data, ConstVectorRef q);
/// Centre of mass [m] and its velocity data.vcom [m/s], both in the world frame, at (q, v).
/// Returns data.com. Runs forwardKinematics(q, v).
const Vector3& centerOfMass(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);

/// data.Jcom (3×nv) with ċom = Jcom v, world frame [m/s per unit of v], and data.com [m].
/// Runs forwardKinematics(q).
const Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobianCenterOfMass(const Model& model, Data& data, ConstVectorRef q);

}  // namespace spindle
