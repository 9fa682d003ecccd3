#pragma once
/// @file kinematics.hpp
/// @brief Forward kinematics of all bodies and frames: placement, body twist, body acceleration.

#include "spindle/algorithms/configuration.hpp"
#include "spindle/model/data.hpp"

namespace spindle {

/// Placements at q (size nq): data.X_parent, data.oMi [m] (and the joint motion subspaces data.S).
/// Frames (data.oMf) are not updated: see updateFramePlacements.
void forwardKinematics(const Model& model, Data& data, ConstVectorRef q);
/// Placements and body twists data.v [rad/s, m/s], each in its body's frame, for q̇ = v (size nv).
void forwardKinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);
/// Placements, body twists and body accelerations data.a [rad/s², m/s²] for q̈ = a (size nv): the
/// time derivative of the body twist coordinates, without gravity, each in its body's frame.
void forwardKinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a);

/// Placements, body twists, and the body accelerations at q̈ = 0 (the velocity-product terms that
/// give J̇ q̇ of every frame) into data.a, body frames [rad/s², m/s²].
void forwardKinematicsBias(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v);

/// data.oMf (⁰T_f of every Model::frames entry, world frame [m]) from data.oMi (call after
/// forwardKinematics).
void updateFramePlacements(const Model& model, Data& data);
/// ⁰T_f of one frame (an index into Model::frames): its pose in the world [m] (after
/// forwardKinematics; does not need updateFramePlacements).
SE3 framePlacement(const Model& model, const Data& data, int frame);

/// How a frame twist or Jacobian is expressed.
enum class ReferenceFrame {
  Body,          ///< body-fixed: (ω, v) of the frame, in the frame's own coordinates
  Space,         ///< spatial: (ω, v) in world coordinates, v of the point at the world origin
  WorldAligned,  ///< ω and the velocity of the frame origin, both in world coordinates
};

/// Twist (ω, v) [rad/s, m/s] of a frame (an index into Model::frames) in the representation
/// `ref` (after forwardKinematics with v).
Motion frameVelocity(const Model& model, const Data& data, int frame, ReferenceFrame ref);
/// Acceleration [rad/s², m/s²] of a frame (after forwardKinematics with v and a, or
/// forwardKinematicsBias for J̇ q̇). For Body and Space this is the
/// time derivative of the twist coordinates; for WorldAligned it is the classical acceleration
/// (ω̇, p̈) of the frame origin.
Motion frameAcceleration(const Model& model, const Data& data, int frame, ReferenceFrame ref);

}  // namespace spindle
