#pragma once
/// @file center_of_mass.hpp
/// @brief Centre of mass of the whole system, its velocity and Jacobian, in the world frame.

#include "spindle/algorithms/configuration.hpp"
#include "spindle/model/data.hpp"

namespace spindle {

/// data.com [m] (and data.vcom [m/s] when v is given). Runs forwardKinematics.
const Vector3& centerOfMass(const Model& model, Data& data, ConstVectorRef q);
const Vector3& centerOfMass(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);

/// data.Jcom (3×nv) with ċom = Jcom v, and data.com. Runs forwardKinematics(q).
const Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobianCenterOfMass(const Model& model, Data& data,
                                                                     ConstVectorRef q);

}  // namespace spindle
