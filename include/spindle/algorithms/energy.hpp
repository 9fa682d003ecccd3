#pragma once
/// @file energy.hpp
/// @brief Kinetic and potential energy of the system.

#include "spindle/algorithms/configuration.hpp"
#include "spindle/model/data.hpp"

namespace spindle {

/// ½ Σ Vᵢᵀ Mᵢ Vᵢ [J]. Runs forwardKinematics(q, v).
double kineticEnergy(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);
/// −Σ mᵢ gᵀ cᵢ [J], zero when all centres of mass are at the world origin. Runs forwardKinematics(q).
double potentialEnergy(const Model& model, Data& data, ConstVectorRef q);

}  // namespace spindle
