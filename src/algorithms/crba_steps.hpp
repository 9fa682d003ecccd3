#pragma once
// The steps of the composite rigid body algorithm, shared by crba() and massMatrixAndRnea().

#include "joint_calc.hpp"

namespace spindle::detail {

/// Up to this size the lower triangle is written together with the upper one: M (18 KB) stays in
/// the L1 cache, and the strided stores cost less than a second pass. Larger matrices are mirrored
/// afterwards (measured on the 38- and 83-DOF RH5 trees, docs/benchmarks.md).
constexpr int kMirrorInLoopMaxNv = 48;

/// World-frame placements, composite inertias (initialised to each body's own) and subspaces.
inline void placeBodies(const Model& model, Data& data, ConstVectorRef q) {
  detail::revoluteSinCos(model, data, q);
  for (int i = 1; i < model.nbodies; ++i) {
    detail::jointPlacement(model, data, i, q);
    const SE3& oMi = data.oMi[i] = data.oMi[model.parent[i]] * data.X_parent[i];
    data.Ycrb[i] = model.inertia[i].transformedBy(oMi);
    detail::worldSubspace(model, data, i, oMi);
  }
}

/// The wrench (fn, ff) that accelerates the composite body Y along the world subspace column s,
/// kept as two 3-vectors: assembling a Vector6 from them stalls on store forwarding.
inline void compositeWrench(const Inertia& Y, const Vector6& s, Vector3& fn, Vector3& ff) {
  const Vector3 sw = s.head<3>();
  const Vector3 sv = s.tail<3>();
  const Vector3& h = Y.firstMoment();
  fn = Y.inertiaOrigin() * sw + h.cross(sv);
  ff = Y.mass() * sv - h.cross(sw);
}

/// Column c (a coordinate of joint i): rows of joint i up to the diagonal, then of every ancestor.
inline void fillColumn(const Model& model, Data& data, int i, int c, bool mirror_in_loop) {
  const std::vector<Vector6>& Sw = data.S_world;
  Vector3 fn;
  Vector3 ff;
  compositeWrench(data.Ycrb[i], Sw[c], fn, ff);
  MatrixX& M = data.M;
  int row_begin = model.idx_v[i];
  int row_end = c + 1;
  for (int j = i; j > 0;) {
    for (int r = row_begin; r < row_end; ++r) {
      M(r, c) = fn.dot(Sw[r].head<3>()) + ff.dot(Sw[r].tail<3>());
      if (mirror_in_loop) {
        M(c, r) = M(r, c);
      }
    }
    j = model.parent[j];
    row_begin = model.idx_v[j];
    row_end = row_begin + model.joint_nv[j];
  }
}

inline void mirrorUpperToLower(MatrixX& M) {
  for (int c = 0; c < M.cols(); ++c) {
    for (int r = c + 1; r < M.rows(); ++r) {
      M(r, c) = M(c, r);
    }
  }
}

/// The column sweep from the leaves: every column of joint i once the composite inertia of body
/// i holds its whole subtree, then body i's into its parent's; the armature on the diagonal.
inline void fillColumns(const Model& model, Data& data) {
  const bool mirror_in_loop = model.nv <= kMirrorInLoopMaxNv;
  for (int i = model.nbodies - 1; i >= 1; --i) {
    const int iv = model.idx_v[i];
    for (int c = iv; c < iv + model.joint_nv[i]; ++c) {
      fillColumn(model, data, i, c, mirror_in_loop);
    }
    const int p = model.parent[i];
    if (p > 0) {
      data.Ycrb[p] += data.Ycrb[i];
    }
  }
  if (!mirror_in_loop) {
    mirrorUpperToLower(data.M);
  }
  data.M.diagonal() += model.armature;
}

}  // namespace spindle::detail
