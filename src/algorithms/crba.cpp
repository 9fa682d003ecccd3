#include "spindle/algorithms/crba.hpp"

#include "joint_calc.hpp"

namespace spindle {

const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q) {
  for (int i = 1; i < model.nbodies; ++i) {
    detail::jointPlacement(model, data, i, q);
    data.Ycrb[i] = model.inertia[i];
  }
  MatrixX& M = data.M;
  // Only the upper triangle (ancestor rows) is computed; the lower one is mirrored at the end.
  for (int i = model.nbodies - 1; i >= 1; --i) {
    const int iv = model.idx_v[i];
    for (int k = 0; k < model.joint_nv[i]; ++k) {
      // Force needed to accelerate the composite body i along this column, carried to the root.
      Force F = data.Ycrb[i] * detail::subspaceColumn(model, data, i, k);
      for (int kk = 0; kk <= k; ++kk) M(iv + kk, iv + k) = F.dot(detail::subspaceColumn(model, data, i, kk));
      for (int j = i; model.parent[j] > 0;) {
        F = data.X_parent[j].act(F);
        j = model.parent[j];
        const int jv = model.idx_v[j];
        if (model.joint_type[j] == JointType::Floating) {
          // Sᵀ F with S = 1: the wrench itself.
          M.block<3, 1>(jv, iv + k) = F.n;
          M.block<3, 1>(jv + 3, iv + k) = F.f;
        } else {
          M(jv, iv + k) = F.dot(data.S[j]);
        }
      }
    }
    const int p = model.parent[i];
    if (p > 0) data.Ycrb[p] += data.Ycrb[i].transformedBy(data.X_parent[i]);
  }
  for (int c = 0; c < model.nv; ++c) {
    for (int r = c + 1; r < model.nv; ++r) M(r, c) = M(c, r);
  }
  M.diagonal() += model.armature;
  return M;
}

}  // namespace spindle
