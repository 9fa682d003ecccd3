#include "spindle/algorithms/mass_matrix_and_rnea.hpp"

#include "crba_steps.hpp"
#include "world_rnea.hpp"

namespace spindle {

namespace {

/// S q̇ of joint i in the world frame, from the world subspace columns.
template <typename VVec>
Motion worldJointMotion(const Model& model, const Data& data, int i, const VVec& v) {
  const int iv = model.idx_v[i];
  Motion m = Motion::Zero();
  for (int k = 0; k < model.joint_nv[i]; ++k) {
    const Vector6& s = data.S_world[iv + k];
    m.w += s.head<3>() * v[iv + k];
    m.v += s.tail<3>() * v[iv + k];
  }
  return m;
}

}  // namespace

// Spatial twists, accelerations and wrenches transform covariantly (Ad_T [v₁, v₂] = [Ad_T v₁,
// Ad_T v₂] and likewise for the dual), so the body-frame recursion holds in the world frame term by
// term: a_i = a_p + S_i q̈_i + v_i × S_i q̇_i, f_i = Y_i a_i + v_i ×* Y_i v_i, and a child's wrench
// adds to its parent's as it is. The world inertias Y_i are those placeBodies computes for the
// composite pass, before the column sweep accumulates them.
void detail::placeAndWorldRnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a,
                               const ExternalForces* f_ext) {
  detail::placeBodies(model, data, q);
  data.ov[0] = Motion::Zero();
  data.oa[0] = Motion(Vector3::Zero(), -model.gravity);
  for (int i = 1; i < model.nbodies; ++i) {
    const int p = model.parent[i];
    const Motion vj = worldJointMotion(model, data, i, v);
    const Motion vi = data.ov[p] + vj;
    data.ov[i] = vi;
    const Motion ai = data.oa[p] + worldJointMotion(model, data, i, a) + vi.cross(vj);
    data.oa[i] = ai;
    const Inertia& Y = data.Ycrb[i];
    Force fi = Y * ai + crossDual(vi, Y * vi);
    if (f_ext) fi -= data.oMi[i].act((*f_ext)[i]);
    data.of[i] = fi;
  }
  for (int i = model.nbodies - 1; i >= 1; --i) {
    const int iv = model.idx_v[i];
    const Force& fi = data.of[i];
    for (int k = 0; k < model.joint_nv[i]; ++k) {
      const Vector6& s = data.S_world[iv + k];
      data.tau[iv + k] = fi.n.dot(s.head<3>()) + fi.f.dot(s.tail<3>());
    }
    const int p = model.parent[i];
    if (p > 0) data.of[p] += fi;
  }
  data.tau += model.armature.cwiseProduct(a);
}

void massMatrixAndRnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a,
                       const ExternalForces* f_ext) {
  detail::placeAndWorldRnea(model, data, q, v, a, f_ext);
  detail::fillColumns(model, data);
}

}  // namespace spindle
