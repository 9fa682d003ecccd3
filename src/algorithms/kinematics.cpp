#include "spindle/algorithms/kinematics.hpp"

#include "joint_calc.hpp"

namespace spindle {

void forwardKinematics(const Model& model, Data& data, ConstVectorRef q) {
  detail::revoluteSinCos(model, data, q);
  for (int i = 1; i < model.nbodies; ++i) {
    detail::jointPlacement(model, data, i, q);
    data.oMi[i] = data.oMi[model.parent[i]] * data.X_parent[i];
  }
}

void forwardKinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  detail::revoluteSinCos(model, data, q);
  for (int i = 1; i < model.nbodies; ++i) {
    const int p = model.parent[i];
    detail::jointPlacement(model, data, i, q);
    data.oMi[i] = data.oMi[p] * data.X_parent[i];
    data.v[i] = data.X_parent[i].actInv(data.v[p]) + detail::jointVelocity(model, data, i, v);
  }
}

void forwardKinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a) {
  detail::revoluteSinCos(model, data, q);
  for (int i = 1; i < model.nbodies; ++i) {
    const int p = model.parent[i];
    detail::jointPlacement(model, data, i, q);
    data.oMi[i] = data.oMi[p] * data.X_parent[i];
    const Motion vj = detail::jointVelocity(model, data, i, v);
    data.v[i] = data.X_parent[i].actInv(data.v[p]) + vj;
    data.a[i] = data.X_parent[i].actInv(data.a[p]) + detail::jointVelocity(model, data, i, a) + data.v[i].cross(vj);
  }
}

void forwardKinematicsBias(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  detail::revoluteSinCos(model, data, q);
  for (int i = 1; i < model.nbodies; ++i) {
    const int p = model.parent[i];
    detail::jointPlacement(model, data, i, q);
    data.oMi[i] = data.oMi[p] * data.X_parent[i];
    const Motion vj = detail::jointVelocity(model, data, i, v);
    data.v[i] = data.X_parent[i].actInv(data.v[p]) + vj;
    data.a[i] = data.X_parent[i].actInv(data.a[p]) + data.v[i].cross(vj);
  }
}

void updateFramePlacements(const Model& model, Data& data) {
  for (std::size_t k = 0; k < model.frames.size(); ++k) {
    data.oMf[k] = data.oMi[model.frames[k].body] * model.frames[k].placement;
  }
}

SE3 framePlacement(const Model& model, const Data& data, int frame) {
  const Frame& f = model.frames[frame];
  return data.oMi[f.body] * f.placement;
}

Motion frameVelocity(const Model& model, const Data& data, int frame, ReferenceFrame ref) {
  const Frame& f = model.frames[frame];
  Motion v_frame = f.placement.actInv(data.v[f.body]);  // not const: `return v_frame` moves
  if (ref == ReferenceFrame::Body) return v_frame;
  const SE3 oMf = data.oMi[f.body] * f.placement;
  if (ref == ReferenceFrame::Space) return oMf.act(v_frame);
  return {oMf.R * v_frame.w, oMf.R * v_frame.v};
}

Motion frameAcceleration(const Model& model, const Data& data, int frame, ReferenceFrame ref) {
  const Frame& f = model.frames[frame];
  Motion a_frame = f.placement.actInv(data.a[f.body]);  // not const: `return a_frame` moves
  if (ref == ReferenceFrame::Body) return a_frame;
  const SE3 oMf = data.oMi[f.body] * f.placement;
  // d/dt (Ad_T V_b) = Ad_T (V̇_b + ad_{V_b} V_b) = Ad_T V̇_b.
  if (ref == ReferenceFrame::Space) return oMf.act(a_frame);
  // Classical acceleration of the origin: p̈ = R (v̇_b + ω_b × v_b).
  const Motion v_frame = f.placement.actInv(data.v[f.body]);
  return {oMf.R * a_frame.w, oMf.R * (a_frame.v + v_frame.w.cross(v_frame.v))};
}

}  // namespace spindle
