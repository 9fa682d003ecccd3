#include "spindle/algorithms/jacobian.hpp"

#include "joint_calc.hpp"

namespace spindle {

void frameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame ref, Eigen::Ref<Matrix6X> J) {
  const Frame& f = model.frames[frame];
  const SE3 oMf = data.oMi[f.body] * f.placement;
  J.setZero();
  // Column of joint j in space representation is Ad_{⁰T_j} S_j; the other representations are
  // a change of coordinates of that twist.
  for (int j : model.support[f.body]) {
    const int iv = model.idx_v[j];
    const int nvj = model.joint_nv[j];
    for (int k = 0; k < nvj; ++k) {
      const Motion s_space = data.oMi[j].act(detail::subspaceColumn(model, data, j, k));
      Motion col;
      switch (ref) {
        case ReferenceFrame::Space: col = s_space; break;
        case ReferenceFrame::Body: col = oMf.actInv(s_space); break;
        case ReferenceFrame::WorldAligned: col = Motion(s_space.w, s_space.v + s_space.w.cross(oMf.p)); break;
      }
      J.col(iv + k).head<3>() = col.w;
      J.col(iv + k).tail<3>() = col.v;
    }
  }
}

Motion frameJacobianTimeVariationTimesVelocity(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                               int frame, ReferenceFrame ref) {
  // With q̈ = 0 the acceleration recursion yields exactly J̇ q̇.
  forwardKinematicsBias(model, data, q, v);
  return frameAcceleration(model, data, frame, ref);
}

}  // namespace spindle
