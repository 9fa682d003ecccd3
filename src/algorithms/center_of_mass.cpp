#include "spindle/algorithms/center_of_mass.hpp"

#include "joint_calc.hpp"
#include "spindle/algorithms/kinematics.hpp"

namespace spindle {

namespace {
double sumFirstMoments(const Model& model, Data& data) {
  double mass = 0.0;
  data.com.setZero();
  for (int i = 1; i < model.nbodies; ++i) {
    const Inertia& I = model.inertia[i];
    mass += I.mass();
    data.com += data.oMi[i].R * I.firstMoment() + I.mass() * data.oMi[i].p;
  }
  return mass;
}
}  // namespace

const Vector3& centerOfMass(const Model& model, Data& data, ConstVectorRef q) {
  forwardKinematics(model, data, q);
  const double mass = sumFirstMoments(model, data);
  if (mass > 0.0) data.com /= mass;
  return data.com;
}

const Vector3& centerOfMass(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  forwardKinematics(model, data, q, v);
  const double mass = sumFirstMoments(model, data);
  data.vcom.setZero();
  for (int i = 1; i < model.nbodies; ++i) {
    // Linear momentum of body i in the world: R (m v_b + ω_b × h).
    const Inertia& I = model.inertia[i];
    data.vcom += data.oMi[i].R * (I.mass() * data.v[i].v + data.v[i].w.cross(I.firstMoment()));
  }
  if (mass > 0.0) {
    data.com /= mass;
    data.vcom /= mass;
  }
  return data.com;
}

const Eigen::Matrix<double, 3, Eigen::Dynamic>& jacobianCenterOfMass(const Model& model, Data& data, ConstVectorRef q) {
  forwardKinematics(model, data, q);
  for (int i = 0; i < model.nbodies; ++i) {
    data.subtree_mass[i] = 0.0;
    data.subtree_h[i].setZero();
  }
  for (int i = model.nbodies - 1; i >= 1; --i) {
    const Inertia& I = model.inertia[i];
    data.subtree_mass[i] += I.mass();
    data.subtree_h[i] += data.oMi[i].R * I.firstMoment() + I.mass() * data.oMi[i].p;
    const int p = model.parent[i];
    data.subtree_mass[p] += data.subtree_mass[i];
    data.subtree_h[p] += data.subtree_h[i];
  }
  const double mass = data.subtree_mass[0];
  const double inv = mass > 0.0 ? 1.0 / mass : 0.0;
  data.com = data.subtree_h[0] * inv;
  // A spatial column (ω, v) moves the subtree's centre of mass with v + ω × c_sub.
  for (int i = 1; i < model.nbodies; ++i) {
    const int iv = model.idx_v[i];
    for (int k = 0; k < model.joint_nv[i]; ++k) {
      const Motion s = data.oMi[i].act(detail::subspaceColumn(model, data, i, k));
      data.Jcom.col(iv + k) = (data.subtree_mass[i] * s.v + s.w.cross(data.subtree_h[i])) * inv;
    }
  }
  return data.Jcom;
}

}  // namespace spindle
