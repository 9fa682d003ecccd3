#include "spindle/algorithms/energy.hpp"

#include "spindle/algorithms/kinematics.hpp"

namespace spindle {

double kineticEnergy(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  forwardKinematics(model, data, q, v);
  double T = 0.0;
  for (int i = 1; i < model.nbodies; ++i) T += model.inertia[i].kineticEnergy(data.v[i]);
  return T + 0.5 * v.dot(model.armature.cwiseProduct(v));
}

double potentialEnergy(const Model& model, Data& data, ConstVectorRef q) {
  forwardKinematics(model, data, q);
  double V = 0.0;
  for (int i = 1; i < model.nbodies; ++i) {
    const Inertia& I = model.inertia[i];
    V -= model.gravity.dot(data.oMi[i].R * I.firstMoment() + I.mass() * data.oMi[i].p);
  }
  return V;
}

}  // namespace spindle
