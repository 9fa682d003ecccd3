#include "spindle/algorithms/aba.hpp"

#include <cmath>
#include <string>

#include "joint_calc.hpp"
#include "spindle/error.hpp"

namespace spindle {

namespace {
[[noreturn]] void throwSingular(const Model& model, int i, double d) {
  throw NumericalError(model.source_file, "joint '" + model.joint_name[i] + "'",
                       "articulated inertia about the joint axis is " + std::to_string(d) +
                           " (massless or inertia-free subtree): forward dynamics is singular");
}
}  // namespace

const VectorX& aba(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau,
                   const ExternalForces* f_ext) {
  for (int i = 1; i < model.nbodies; ++i) {
    const int p = model.parent[i];
    detail::jointPlacement(model, data, i, q);
    const Motion vj = detail::jointVelocity(model, data, i, v);
    data.v[i] = data.X_parent[i].actInv(data.v[p]) + vj;
    data.c[i] = data.v[i].cross(vj);
    const Inertia& I = model.inertia[i];
    data.IA[i] = I.matrix();
    Force pA = crossDual(data.v[i], I * data.v[i]);
    if (f_ext) pA -= (*f_ext)[i];
    data.pA[i] = pA.toVector();
  }

  for (int i = model.nbodies - 1; i >= 1; --i) {
    const int p = model.parent[i];
    const int iv = model.idx_v[i];
    const Matrix6& IA = data.IA[i];
    if (model.joint_type[i] == JointType::Floating) {  // IA is kept: the third pass needs it
      Matrix6 D = IA;
      D.diagonal() += model.armature.segment<6>(iv);
      Eigen::LLT<Matrix6> llt(D);
      if (llt.info() != Eigen::Success) throwSingular(model, i, IA.determinant());
      data.Dinv_ff[i] = llt.solve(Matrix6::Identity());
      data.u.segment<6>(iv) = tau.segment<6>(iv) - data.pA[i];
      if (p > 0) {
        const Matrix6 Ia = IA - IA * data.Dinv_ff[i] * IA;
        const Vector6 pa = data.pA[i] + Ia * data.c[i].toVector() + IA * (data.Dinv_ff[i] * data.u.segment<6>(iv));
        detail::addTransformedInertia(data.X_parent[i], Ia, data.IA[p]);
        data.pA[p] += data.X_parent[i].act(Force(pa)).toVector();
      }
      continue;
    }
    // U = IA S with S = (axis, 0) or (0, axis): three columns of IA, not a 6×6 product.
    const Vector3& ax = model.axis[i];
    const bool revolute = model.joint_type[i] == JointType::Revolute;
    const Vector6 U = revolute ? Vector6(IA.leftCols<3>() * ax) : Vector6(IA.rightCols<3>() * ax);
    const double D = (revolute ? U.head<3>().dot(ax) : U.tail<3>().dot(ax)) + model.armature[iv];
    if (!(D > 0.0)) throwSingular(model, i, D);
    const double Dinv = 1.0 / D;
    data.U.col(iv) = U;
    data.D_inv[iv] = Dinv;
    const double u = tau[iv] - (revolute ? data.pA[i].head<3>().dot(ax) : data.pA[i].tail<3>().dot(ax));
    data.u[iv] = u;
    if (p > 0) {
      // IA is not needed after this pass for 1-DOF joints: turn it into Ia in place.
      Matrix6& Ia = data.IA[i];
      Ia.noalias() -= (Dinv * U) * U.transpose();
      Vector6 pa = data.pA[i] + U * (Dinv * u);
      pa.noalias() += Ia * data.c[i].toVector();
      detail::addTransformedInertia(data.X_parent[i], Ia, data.IA[p]);
      data.pA[p] += data.X_parent[i].act(Force(pa)).toVector();
    }
  }

  data.a_g[0] = Motion(Vector3::Zero(), -model.gravity);
  for (int i = 1; i < model.nbodies; ++i) {
    const int p = model.parent[i];
    const int iv = model.idx_v[i];
    const Vector6 a_pre = (data.X_parent[i].actInv(data.a_g[p]) + data.c[i]).toVector();
    if (model.joint_type[i] == JointType::Floating) {
      const Vector6 dd = data.Dinv_ff[i] * (data.u.segment<6>(iv) - data.IA[i] * a_pre);
      data.ddq.segment<6>(iv) = dd;
      data.a_g[i] = Motion(Vector6(a_pre + dd));
      continue;
    }
    const double dd = data.D_inv[iv] * (data.u[iv] - data.U.col(iv).dot(a_pre));
    data.ddq[iv] = dd;
    data.a_g[i] = Motion(a_pre) + data.S[i] * dd;
  }
  return data.ddq;
}

}  // namespace spindle
