#pragma once
/// @file crba.hpp
/// @brief The joint-space inertia matrix by the composite rigid body algorithm.

#include "spindle/algorithms/configuration.hpp"
#include "spindle/model/data.hpp"

namespace spindle {

/// M(q) (nv×nv, symmetric, both triangles filled) into data.M.
const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q);

}  // namespace spindle
