#include "spindle/algorithms/rnea.hpp"

#include "joint_calc.hpp"

namespace spindle {

namespace {
// Shared body of RNEA and its special cases. `with_v`/`with_a` skip work for g(q) and nle.
template <bool with_v, bool with_a, typename Out>
void rneaPasses(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a,
                const ExternalForces* f_ext, Out& out) {
  // Gravity enters as an upward acceleration of the world (book: V̇_base = −g).
  detail::revoluteSinCos(model, data, q);
  data.v[0] = Motion::Zero();
  data.a_g[0] = Motion(Vector3::Zero(), -model.gravity);
  for (int i = 1; i < model.nbodies; ++i) {
    const int p = model.parent[i];
    detail::jointPlacement(model, data, i, q);
    const SE3& X = data.X_parent[i];
    Motion ai = X.actInv(data.a_g[p]);
    if constexpr (with_v) {
      const Motion vj = detail::jointVelocity(model, data, i, v);
      data.v[i] = X.actInv(data.v[p]) + vj;
      ai += data.v[i].cross(vj);
    }
    if constexpr (with_a) ai += detail::jointVelocity(model, data, i, a);
    data.a_g[i] = ai;
    const Inertia& I = model.inertia[i];
    data.f[i] = I * ai;
    if constexpr (with_v) data.f[i] += crossDual(data.v[i], I * data.v[i]);
    if (f_ext) data.f[i] -= (*f_ext)[i];
  }
  for (int i = model.nbodies - 1; i >= 1; --i) {
    detail::projectForce(model, data, i, data.f[i], out);
    const int p = model.parent[i];
    if (p > 0) data.f[p] += data.X_parent[i].act(data.f[i]);
  }
  if constexpr (with_a) out += model.armature.cwiseProduct(a);
}
}  // namespace

const VectorX& rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a,
                    const ExternalForces* f_ext) {
  rneaPasses<true, true>(model, data, q, v, a, f_ext, data.tau);
  return data.tau;
}

const VectorX& nonLinearEffects(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) {
  rneaPasses<true, false>(model, data, q, v, v, nullptr, data.nle);
  return data.nle;
}

const VectorX& generalizedGravity(const Model& model, Data& data, ConstVectorRef q) {
  rneaPasses<false, false>(model, data, q, q, q, nullptr, data.g);
  return data.g;
}

}  // namespace spindle
