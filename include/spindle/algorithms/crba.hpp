#pragma once
/// @file crba.hpp
/// @brief The joint-space inertia matrix by the composite rigid body algorithm.

#include "spindle/algorithms/configuration.hpp"
#include "spindle/model/data.hpp"

namespace spindle {

/// M(q) (nv×nv, symmetric, both triangles filled) into data.M (returned), including
/// Model::armature on the diagonal. Entries [kg m², kg m, kg] by joint kinds; a free flyer's block
/// is in its body-twist coordinates. Updates data.X_parent and data.S (not data.oMi).
const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q);

}  // namespace spindle
