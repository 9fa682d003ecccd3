#pragma once
/// @file energy.hpp
/// @brief Kinetic and potential energy of the system.

#include "spindle/algorithms/configuration.hpp"
#include "spindle/model/data.hpp"

namespace spindle {

/// Kinetic energy ½ Σ Vᵢᵀ Mᵢ Vᵢ + ½ Σ armature_k v_k² [J] (body twists Vᵢ, body inertias Mᵢ) at
/// q, v [rad/s, m/s]. Runs forwardKinematics(q, v).
double kineticEnergy(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);
/// Potential energy −Σ mᵢ gᵀ cᵢ [J] with cᵢ the centres of mass in the world frame [m] and g =
/// Model::gravity; zero when all centres of mass are at the world origin. Runs forwardKinematics(q).
double potentialEnergy(const Model& model, Data& data, ConstVectorRef q);

}  // namespace spindle
