#include "spindle/model/data.hpp"

namespace spindle {

Data::Data(const Model& model)
    : X_parent(model.nbodies),
      oMi(model.nbodies),
      sin_q(model.nbodies, 0.0),
      cos_q(model.nbodies, 1.0),
      v(model.nbodies),
      a(model.nbodies),
      a_g(model.nbodies),
      f(model.nbodies),
      oMf(model.frames.size()),
      S(model.nbodies),
      c(model.nbodies),
      tau(VectorX::Zero(model.nv)),
      M(MatrixX::Zero(model.nv, model.nv)),
      nle(VectorX::Zero(model.nv)),
      g(VectorX::Zero(model.nv)),
      ddq(VectorX::Zero(model.nv)),
      Ycrb(model.nbodies),
      S_world(model.nv, Vector6::Zero()),
      ov(model.nbodies),
      oa(model.nbodies),
      of(model.nbodies),
      IA(model.nbodies, Matrix6::Zero()),
      pA(model.nbodies, Vector6::Zero()),
      v_world(model.nbodies, Vector6::Zero()),
      c_world(model.nbodies, Vector6::Zero()),
      a_world(model.nbodies, Vector6::Zero()),
      U(Matrix6X::Zero(6, model.nv)),
      D_inv(VectorX::Zero(model.nv)),
      u(VectorX::Zero(model.nv)),
      Dinv_ff(model.nbodies, Matrix6::Zero()),
      Jcom(Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, model.nv)),
      subtree_h(model.nbodies, Vector3::Zero()),
      subtree_mass(model.nbodies, 0.0),
      J(Matrix6X::Zero(6, model.nv)) {}

}  // namespace spindle
