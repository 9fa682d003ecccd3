#include "spindle/algorithms/crba.hpp"

#include "joint_calc.hpp"

namespace spindle {

const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q) {
  for (int i = 1; i < model.nbodies; ++i) {
    detail::jointPlacement(model, data, i, q);
    data.Ycrb[i] = model.inertia[i];
  }
  MatrixX& M = data.M;
  for (int i = model.nbodies - 1; i >= 1; --i) {
    const int iv = model.idx_v[i];
    for (int k = 0; k < model.joint_nv[i]; ++k) {
      // Force needed to accelerate the composite body i along this column, carried to the root.
      Force F = data.Ycrb[i] * detail::subspaceColumn(model, data, i, k);
      for (int kk = 0; kk < model.joint_nv[i]; ++kk)
        M(iv + kk, iv + k) = F.dot(detail::subspaceColumn(model, data, i, kk));
      for (int j = i; model.parent[j] > 0;) {
        F = data.X_parent[j].act(F);
        j = model.parent[j];
        const int jv = model.idx_v[j];
        for (int kk = 0; kk < model.joint_nv[j]; ++kk) {
          const double m = F.dot(detail::subspaceColumn(model, data, j, kk));
          M(jv + kk, iv + k) = m;
          M(iv + k, jv + kk) = m;
        }
      }
    }
    const int p = model.parent[i];
    if (p > 0) data.Ycrb[p] += data.Ycrb[i].transformedBy(data.X_parent[i]);
  }
  M.diagonal() += model.armature;
  return M;
}

}  // namespace spindle
