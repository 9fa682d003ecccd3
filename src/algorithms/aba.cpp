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

Vector6 motionCross(const Vector6& a, const Vector6& b) {
  Vector6 r;
  r.head<3>() = a.head<3>().cross(b.head<3>());
  r.tail<3>() = a.head<3>().cross(b.tail<3>()) + a.tail<3>().cross(b.head<3>());
  return r;
}

/// The six world-frame columns of a free-flyer joint (Ad of its body placement).
Matrix6 freeFlyerColumns(const std::vector<Vector6>& Sw, int iv) {
  Matrix6 S;
  for (int k = 0; k < 6; ++k) S.col(k) = Sw[iv + k];
  return S;
}

}  // namespace

// All spatial quantities are expressed in the world frame (the convention Pinocchio 3 uses for
// its fastest ABA): a child's reduced articulated inertia is then added to its parent's as it is,
// where the body-frame recursion transforms a 6×6 matrix per body. The result q̈ does not depend
// on the frame; a free flyer's q̈ is the derivative of its body twist as in the other algorithms.
const VectorX& aba(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau,
                   const ExternalForces* f_ext) {
  std::vector<Vector6>& Sw = data.S_world;
  detail::revoluteSinCos(model, data, q);
  data.v_world[0].setZero();
  for (int i = 1; i < model.nbodies; ++i) {
    const int p = model.parent[i];
    const int iv = model.idx_v[i];
    detail::jointPlacement(model, data, i, q);
    const SE3& oMi = data.oMi[i] = data.oMi[p] * data.X_parent[i];
    detail::worldSubspace(model, data, i, oMi);
    const Vector6 vj = model.joint_type[i] == JointType::Floating ? Vector6(freeFlyerColumns(Sw, iv) * v.segment<6>(iv))
                                                                  : Vector6(Sw[iv] * v[iv]);
    const Vector6 vi = data.v_world[p] + vj;
    data.v_world[i] = vi;
    data.c_world[i] = motionCross(vi, vj);
    const Inertia Y = model.inertia[i].transformedBy(oMi);
    data.IA[i] = Y.matrix();
    const Motion V(vi);
    Force pA = crossDual(V, Y * V);
    if (f_ext) pA -= oMi.act((*f_ext)[i]);
    data.pA[i] = pA.toVector();
  }

  for (int i = model.nbodies - 1; i >= 1; --i) {
    const int p = model.parent[i];
    const int iv = model.idx_v[i];
    Matrix6& IA = data.IA[i];
    if (model.joint_type[i] == JointType::Floating) {
      const Matrix6 S = freeFlyerColumns(Sw, iv);
      const Matrix6 U = IA * S;
      Matrix6 D = S.transpose() * U;
      D.diagonal() += model.armature.segment<6>(iv);
      const Eigen::LLT<Matrix6> llt(D);
      if (llt.info() != Eigen::Success) throwSingular(model, i, D.determinant());
      data.Dinv_ff[i] = llt.solve(Matrix6::Identity());
      data.U.middleCols<6>(iv) = U;
      data.u.segment<6>(iv) = tau.segment<6>(iv) - S.transpose() * data.pA[i];
      if (p > 0) {
        const Matrix6 UDinv = U * data.Dinv_ff[i];
        IA.noalias() -= UDinv * U.transpose();
        Vector6 pa = data.pA[i] + UDinv * data.u.segment<6>(iv);
        pa.noalias() += IA * data.c_world[i];
        data.IA[p] += IA;
        data.pA[p] += pa;
      }
      continue;
    }
    const Vector6& s = Sw[iv];
    const Vector6 U = IA * s;
    const double D = s.dot(U) + model.armature[iv];
    if (!(D > 0.0)) throwSingular(model, i, D);
    const double Dinv = 1.0 / D;
    data.U.col(iv) = U;
    data.D_inv[iv] = Dinv;
    const double u = tau[iv] - s.dot(data.pA[i]);
    data.u[iv] = u;
    if (p > 0) {
      // IA is not needed after this pass: it becomes the reduced inertia Ia in place.
      IA.noalias() -= (Dinv * U) * U.transpose();
      Vector6 pa = data.pA[i] + U * (Dinv * u);
      pa.noalias() += IA * data.c_world[i];
      data.IA[p] += IA;
      data.pA[p] += pa;
    }
  }

  // Gravity enters as an upward acceleration of the world.
  data.a_world[0].head<3>().setZero();
  data.a_world[0].tail<3>() = -model.gravity;
  for (int i = 1; i < model.nbodies; ++i) {
    const int iv = model.idx_v[i];
    const Vector6 a_pre = data.a_world[model.parent[i]] + data.c_world[i];
    if (model.joint_type[i] == JointType::Floating) {
      const Vector6 dd = data.Dinv_ff[i] * (data.u.segment<6>(iv) - data.U.middleCols<6>(iv).transpose() * a_pre);
      data.ddq.segment<6>(iv) = dd;
      data.a_world[i] = a_pre + freeFlyerColumns(Sw, iv) * dd;
      continue;
    }
    const double dd = data.D_inv[iv] * (data.u[iv] - data.U.col(iv).dot(a_pre));
    data.ddq[iv] = dd;
    data.a_world[i] = a_pre + Sw[iv] * dd;
  }
  return data.ddq;
}

}  // namespace spindle
