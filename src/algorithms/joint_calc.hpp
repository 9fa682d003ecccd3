#pragma once
// Per-joint kinematics shared by the tree algorithms. One switch on the joint kind per body, no
// virtual call, no allocation.

#include <cmath>

#include "../spatial/sin_cos.hpp"
#include "spindle/model/data.hpp"

namespace spindle::detail {

/// sin and cos of every revolute joint's angle into data.sin_q/cos_q, which jointPlacement
/// reads: every algorithm calls this once before its joint loop. A pass of its own lets the
/// independent evaluations overlap, where one per joint inside the loop would wait on each.
template <typename QVec>
inline void revoluteSinCos(const Model& model, Data& data, const QVec& q) {
  for (int i = 1; i < model.nbodies; ++i) {
    if (model.joint_type[i] == JointType::Revolute) sinCos(q[model.idx_q[i]], data.sin_q[i], data.cos_q[i]);
  }
}

/// Rotation about a unit axis by the angle whose sine and cosine are s and c (Rodrigues).
inline Matrix3 axisRotation(const Vector3& a, double s, double c) {
  const double t = 1.0 - c;
  Matrix3 R;
  R << c + t * a.x() * a.x(), t * a.x() * a.y() - s * a.z(), t * a.x() * a.z() + s * a.y(),
      t * a.x() * a.y() + s * a.z(), c + t * a.y() * a.y(), t * a.y() * a.z() - s * a.x(),
      t * a.x() * a.z() - s * a.y(), t * a.y() * a.z() + s * a.x(), c + t * a.z() * a.z();
  return R;
}

/// k if the unit vector a is ±e_k (the other two components exactly zero), else −1.
inline int coordinateAxis(const Vector3& a) {
  if (a.y() == 0.0 && a.z() == 0.0) return 0;
  if (a.x() == 0.0 && a.z() == 0.0) return 1;
  if (a.x() == 0.0 && a.y() == 0.0) return 2;
  return -1;
}

/// ᵖT_i(q) of body i into data.X_parent[i], and its 1-DOF motion subspace into data.S[i]; a
/// revolute joint's angle enters through data.sin_q/cos_q (revoluteSinCos of the same q).
template <typename QVec>
inline void jointPlacement(const Model& model, Data& data, int i, const QVec& q) {
  const SE3& P = model.joint_placement[i];
  const int iq = model.idx_q[i];
  SE3& X = data.X_parent[i];
  switch (model.joint_type[i]) {
    case JointType::Revolute: {
      const Vector3& a = model.axis[i];
      const int k = coordinateAxis(a);
      if (k >= 0) {
        // Most URDF axes are ±x, ±y or ±z: the rotation only mixes the other two columns of P.R.
        const double s = a[k] * data.sin_q[i];
        const double c = data.cos_q[i];
        const int k1 = (k + 1) % 3;
        const int k2 = (k + 2) % 3;
        X.R.col(k1) = c * P.R.col(k1) + s * P.R.col(k2);
        X.R.col(k2) = c * P.R.col(k2) - s * P.R.col(k1);
        X.R.col(k) = P.R.col(k);
      } else {
        X.R.noalias() = P.R * axisRotation(a, data.sin_q[i], data.cos_q[i]);
      }
      X.p = P.p;
      data.S[i] = Motion(a, Vector3::Zero());
      break;
    }
    case JointType::Prismatic:
      X.R = P.R;
      X.p.noalias() = P.p + P.R * (model.axis[i] * q[iq]);
      data.S[i] = Motion(Vector3::Zero(), model.axis[i]);
      break;
    case JointType::Floating: {
      const Quaternion quat(q[iq + 6], q[iq + 3], q[iq + 4], q[iq + 5]);
      X.R.noalias() = P.R * quat.toRotationMatrix();
      X.p.noalias() = P.p + P.R * Vector3(q[iq], q[iq + 1], q[iq + 2]);
      break;
    }
  }
}

/// The motion-subspace columns of joint i in the world frame into data.S_world[idx_v[i] ...],
/// given ⁰T_i; a free flyer's six columns are those of Ad_{⁰T_i} (used by the CRBA and the ABA).
inline void worldSubspace(const Model& model, Data& data, int i, const SE3& oMi) {
  std::vector<Vector6>& Sw = data.S_world;
  const int iv = model.idx_v[i];
  if (model.joint_type[i] == JointType::Floating) {
    // Unit angular rates about and unit velocities along body i's axes.
    for (int k = 0; k < 3; ++k) {
      const Vector3 e = oMi.R.col(k);
      Sw[iv + k].head<3>() = e;
      Sw[iv + k].tail<3>() = oMi.p.cross(e);
      Sw[iv + 3 + k].head<3>().setZero();
      Sw[iv + 3 + k].tail<3>() = e;
    }
    return;
  }
  const Vector3 w = oMi.R * data.S[i].w;
  Sw[iv].head<3>() = w;
  Sw[iv].tail<3>() = oMi.R * data.S[i].v + oMi.p.cross(w);
}

/// Joint velocity S q̇ in the child frame.
template <typename VVec>
inline Motion jointVelocity(const Model& model, const Data& data, int i, const VVec& v) {
  const int iv = model.idx_v[i];
  if (model.joint_type[i] == JointType::Floating) {
    return Motion(Vector3(v[iv], v[iv + 1], v[iv + 2]), Vector3(v[iv + 3], v[iv + 4], v[iv + 5]));
  }
  return data.S[i] * v[iv];
}

/// Column k of the motion subspace of joint i (k < nv_i), in the child frame.
inline Motion subspaceColumn(const Model& model, const Data& data, int i, int k) {
  if (model.joint_type[i] != JointType::Floating) return data.S[i];
  Motion S;
  if (k < 3) {
    S.w[k] = 1.0;
  } else {
    S.v[k - 3] = 1.0;
  }
  return S;
}

/// Sᵀ W for each velocity coordinate of joint i, written to out[idx_v[i] ...].
template <typename Out>
inline void projectForce(const Model& model, const Data& data, int i, const Force& W, Out& out) {
  const int iv = model.idx_v[i];
  if (model.joint_type[i] == JointType::Floating) {
    out.template segment<3>(iv) = W.n;
    out.template segment<3>(iv + 3) = W.f;
  } else {
    out[iv] = W.dot(data.S[i]);
  }
}

// Used by the tree ABA and the constraint-embedding recursion.
// Ad_{X⁻¹}ᵀ Ia Ad_{X⁻¹}: an articulated inertia of the child, [A B; Bᵀ C] in (ω, v) blocks,
// expressed in the parent frame: rotate the blocks, then shift them by p, which for
// T = [1 0; −[p] 1] gives A − B[p] + [p]Bᵀ − [p]C[p], B + [p]C, C (half the flops of 6×6 products).
inline void addTransformedInertia(const SE3& X, const Matrix6& Ia, Matrix6& out) {
  const Matrix3& R = X.R;
  const Matrix3 A = R * Ia.topLeftCorner<3, 3>() * R.transpose();
  const Matrix3 B = R * Ia.topRightCorner<3, 3>() * R.transpose();
  const Matrix3 C = R * Ia.bottomRightCorner<3, 3>() * R.transpose();
  const Matrix3 P = skew(X.p);
  const Matrix3 PC = P * C;
  const Matrix3 Bp = B + PC;
  out.topLeftCorner<3, 3>().noalias() += A - B * P + P * B.transpose() - PC * P;
  out.topRightCorner<3, 3>() += Bp;
  out.bottomLeftCorner<3, 3>() += Bp.transpose();
  out.bottomRightCorner<3, 3>() += C;
}

}  // namespace spindle::detail
