#include "spindle/hybrid/algorithms.hpp"

#include <algorithm>
#include <string>

#include "close_loops.hpp"
#include "projected_inertia.hpp"
#include "small_inverse.hpp"
#include "small_ldlt.hpp"
#include "small_products.hpp"
#include "spindle/algorithms/center_of_mass.hpp"
#include "spindle/algorithms/jacobian.hpp"
#include "spindle/error.hpp"

namespace spindle {

namespace detail {

void closeLoops(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd) {
  if (y.size() != model.nqy || yd.size() != model.m) {
    throw Error(model.submechanism_file, "y/ẏ",
                "expected " + std::to_string(model.nqy) + " positions and " + std::to_string(model.m) + " velocities");
  }
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    ModuleState& s = data.modules[i];
    mod.closure(y.segment(model.y_offset[i], mod.nqy()), yd.segment(model.yd_offset[i], mod.m()), s);
    data.q.segment(model.q_offset[i], mod.nq()) = s.q;
  }
  data.y = y;
  data.yd = yd;
}

}  // namespace detail

namespace {

using detail::closeLoops;

// G_u,i⁻¹ (or, for redundant actuation p > m, the pseudo-inverse (G_uᵀG_u)⁻¹G_uᵀ) of every
// actuated module into data.Gu_solve, rejecting actuation singularities.
void factorActuatorJacobians(const HybridModel& model, HybridData& data) {
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    if (mod.p() == 0) continue;
    const MatrixX& Gu = data.modules[i].Gu;
    double rc = 0.0;
    if (mod.p() == mod.m()) {
      rc = detail::invertSmall(Gu, data.Gu_solve[i], data.Gu_work[i]);
    } else {
      data.Gu_normal[i].noalias() = Gu.transpose() * Gu;
      rc = detail::invertSmall(data.Gu_normal[i], data.Gu_normal_inv[i], data.Gu_work[i]);
      data.Gu_solve[i].noalias() = data.Gu_normal_inv[i] * Gu.transpose();
    }
    // A relative condition number cannot see a 1×1 G_u go to zero: also compare G_u⁻¹ with the
    // scale of the module's own G (the lambda's dead centre has G_u → 0 while G stays finite).
    const double inv_norm = detail::oneNormSmall(data.Gu_solve[i]);
    const double g_scale = std::max(1.0, detail::maxAbsSmall(data.modules[i].G));
    if (!(rc > 1e-12) || !(inv_norm * g_scale * 1e-6 < 1.0)) {
      throw NumericalError(model.submechanism_file, "module '" + mod.spec().label() + "'",
                           "actuator Jacobian G_u is singular (reciprocal condition " + std::to_string(rc) +
                               ", |G_u^-1| = " + std::to_string(inv_norm) +
                               "): the actuators cannot hold or move the mechanism here");
    }
  }
}

// τ_u,i = G_u,i⁻ᵀ τ_y,i; for redundant actuation the minimum-norm forces G_u (G_uᵀG_u)⁻¹ τ_y
// (the pseudo-inverse of the book's footnote to eq. 7.39).
void actuatorForces(const HybridModel& model, HybridData& data) {
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    if (mod.p() == 0) continue;
    detail::multiplyTransposedSmall(data.Gu_solve[i], data.tau_y.segment(model.yd_offset[i], mod.m()),
                                    data.tau_u.segment(model.u_offset[i], mod.p()));
  }
}

// X ← X G_u,i⁻¹ for a block X with m_i columns, through the preallocated workspace.
template <typename Block>
void rightSolveGu(HybridData& data, int i, int mi, Block&& X) {
  auto b = data.W1.topLeftCorner(X.rows(), mi);
  b.noalias() = X * data.Gu_solve[i];
  X = b;
}

// ẏ_i = G_u,i⁻¹ x for an actuated module (x has p entries; least squares if p > m).
template <typename X, typename Y>
void solveActuated(HybridData& data, int i, const X& x, Y&& out) {
  detail::multiplySmall(data.Gu_solve[i], x, out);
}

// q̇ = G ẏ, q̈ = G ÿ + g, u = Q q and derivatives, block by block.
void propagate(const HybridModel& model, HybridData& data, ConstVectorRef ydd) {
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    const ModuleState& s = data.modules[i];
    const auto ydi = data.yd.segment(model.yd_offset[i], mod.m());
    const auto yddi = ydd.segment(model.yd_offset[i], mod.m());
    auto qd = data.qd.segment(model.v_offset[i], mod.n());
    auto qdd = data.qdd.segment(model.v_offset[i], mod.n());
    detail::multiplySmall(s.G, ydi, qd);
    detail::multiplySmall(s.G, yddi, qdd);
    qdd += s.g;
    for (int r = 0; r < mod.p(); ++r) {
      const int a = mod.activeIndex()[r];
      data.u[model.u_offset[i] + r] = s.q[a];
      data.ud[model.u_offset[i] + r] = qd[a];
      data.udd[model.u_offset[i] + r] = qdd[a];
    }
  }
  data.ydd = ydd;
}

// τ_y = Gᵀ τ block by block.
void projectToIndependent(const HybridModel& model, HybridData& data, const VectorX& tau, VectorX& tau_y) {
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    detail::multiplyTransposedSmall(data.modules[i].G, tau.segment(model.v_offset[i], mod.n()),
                                    tau_y.segment(model.yd_offset[i], mod.m()));
  }
}

// ÿ from data.tau_y, with the loops already closed at (y, ẏ) (data.q, the modules' G and g).
void solveForwardDynamics(const HybridModel& model, HybridData& data, ConstVectorRef yd, const ExternalForces* f_ext) {
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    detail::multiplySmall(data.modules[i].G, yd.segment(model.yd_offset[i], mod.m()),
                          data.qd.segment(model.v_offset[i], mod.n()));
    data.qdd.segment(model.v_offset[i], mod.n()) = data.modules[i].g;  // q̈ at ÿ = 0
  }
  // H_y, and the RNEA at ÿ = 0, which gives C q̇ + g(q) + M g − Jᵀ W_ext, from one set of placements.
  detail::projectedMassMatrixAndRnea(model, data, f_ext);
  projectToIndependent(model, data, data.tree.tau, data.bias_y);
  if (!detail::ldltFactor(data.Hy, data.Hy_factor)) {
    throw NumericalError(model.submechanism_file, "forward dynamics",
                         "the independent-joint mass matrix GᵀMG is not positive definite");
  }
  data.rhs = data.tau_y - data.bias_y;
  detail::ldltSolveInPlace(data.Hy_factor, data.rhs);
  propagate(model, data, data.rhs);
}

}  // namespace

void systemState(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd, ConstVectorRef ydd) {
  closeLoops(model, data, y, yd);
  propagate(model, data, ydd);
}

void forwardSystemState(const HybridModel& model, HybridData& data, ConstVectorRef u, ConstVectorRef ud,
                        ConstVectorRef udd) {
  if (u.size() != model.p || ud.size() != model.p || udd.size() != model.p) {
    throw Error(model.submechanism_file, "u", "expected " + std::to_string(model.p) + " actuator values");
  }
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    if (mod.p() == 0) continue;
    ModuleState& s = data.modules[i];
    mod.independentFromActuated(u.segment(model.u_offset[i], mod.p()), s);
    data.y.segment(model.y_offset[i], mod.nqy()) = s.y;
  }
  factorActuatorJacobians(model, data);
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    if (mod.p() == 0) continue;
    solveActuated(data, i, ud.segment(model.u_offset[i], mod.p()), data.yd.segment(model.yd_offset[i], mod.m()));
  }
  // g depends on ẏ: close once more with the velocities, then ÿ = G_u⁻¹ (ü − Q g).
  closeLoops(model, data, data.y, data.yd);
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    if (mod.p() == 0) continue;
    auto r = data.tmp_p.head(mod.p());
    for (int k = 0; k < mod.p(); ++k) r[k] = udd[model.u_offset[i] + k] - data.modules[i].g[mod.activeIndex()[k]];
    solveActuated(data, i, r, data.ydd.segment(model.yd_offset[i], mod.m()));
  }
  data.rhs = data.ydd;
  propagate(model, data, data.rhs);
}

void inverseDynamics(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                     ConstVectorRef ydd, const ExternalForces* f_ext) {
  systemState(model, data, y, yd, ydd);
  data.tau = rnea(model.tree, data.tree, data.q, data.qd, data.qdd, f_ext);
  projectToIndependent(model, data, data.tau, data.tau_y);
  factorActuatorJacobians(model, data);
  actuatorForces(model, data);
}

void actuatorForcesFromIndependent(const HybridModel& model, HybridData& data, ConstVectorRef tau_y) {
  data.tau_y = tau_y;
  factorActuatorJacobians(model, data);
  actuatorForces(model, data);
}

void forwardDynamics(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                     ConstVectorRef tau_u, const ExternalForces* f_ext) {
  if (tau_u.size() != model.p) {
    throw Error(model.submechanism_file, "τ_u", "expected " + std::to_string(model.p) + " actuator forces");
  }
  closeLoops(model, data, y, yd);
  // τ_y = G_uᵀ τ_u: the actuators' power equals the independent joints' power.
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    auto ty = data.tau_y.segment(model.yd_offset[i], mod.m());
    if (mod.p() == 0) {
      ty.setZero();
    } else {
      detail::multiplyTransposedSmall(data.modules[i].Gu, tau_u.segment(model.u_offset[i], mod.p()), ty);
    }
  }
  data.tau_u = tau_u;
  solveForwardDynamics(model, data, yd, f_ext);
}

void forwardDynamicsIndependent(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                                ConstVectorRef tau_y, const ExternalForces* f_ext) {
  if (tau_y.size() != model.m) {
    throw Error(model.submechanism_file, "τ_y", "expected " + std::to_string(model.m) + " forces");
  }
  data.tau_y = tau_y;
  closeLoops(model, data, y, yd);
  solveForwardDynamics(model, data, yd, f_ext);
}

const MatrixX& independentMassMatrix(const HybridModel& model, HybridData& data, ConstVectorRef y) {
  closeLoops(model, data, y, data.yd.setZero());
  detail::projectedMassMatrix(model, data);
  return data.Hy;
}

const MatrixX& actuationMassMatrix(const HybridModel& model, HybridData& data, ConstVectorRef y) {
  independentMassMatrix(model, data, y);
  factorActuatorJacobians(model, data);
  // Hu = Tᵀ Hy T, T = blockdiag(1 or G_u,i⁻¹): first Hy T (columns), then Tᵀ (rows).
  data.Hu = data.Hy;
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    if (mod.p() == 0) continue;
    if (mod.p() != mod.m()) {
      throw ModelError(model.submechanism_file, "module '" + mod.spec().label() + "'",
                       "the actuation-space inertia needs a square G_u (redundant actuation has no unique one)");
    }
    rightSolveGu(data, i, mod.m(), data.Hu.middleCols(model.yd_offset[i], mod.m()));
  }
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    if (mod.p() == 0) continue;
    auto rows = data.Hu.middleRows(model.yd_offset[i], mod.m());
    auto b = data.W2.topLeftCorner(mod.m(), data.Hu.cols());
    b.noalias() = data.Gu_solve[i].transpose() * rows;
    rows = b;
  }
  return data.Hu;
}

void frameJacobianIndependent(const HybridModel& model, HybridData& data, int frame, ReferenceFrame ref,
                              Eigen::Ref<Matrix6X> Jy) {
  forwardKinematics(model.tree, data.tree, data.q);
  frameJacobian(model.tree, data.tree, frame, ref, data.tree.J);
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    Jy.middleCols(model.yd_offset[i], mod.m()).noalias() =
        data.tree.J.middleCols(model.v_offset[i], mod.n()) * data.modules[i].G;
  }
}

void frameJacobianActuation(const HybridModel& model, HybridData& data, int frame, ReferenceFrame ref,
                            Eigen::Ref<Matrix6X> Ju) {
  frameJacobianIndependent(model, data, frame, ref, Ju);
  factorActuatorJacobians(model, data);
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    if (mod.p() == 0) continue;
    if (mod.p() != mod.m()) {
      throw ModelError(model.submechanism_file, "module '" + mod.spec().label() + "'",
                       "actuation-space Jacobian needs a square G_u");
    }
    rightSolveGu(data, i, mod.m(), Ju.middleCols(model.yd_offset[i], mod.m()));
  }
}

void comJacobianIndependent(const HybridModel& model, HybridData& data,
                            Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jy) {
  jacobianCenterOfMass(model.tree, data.tree, data.q);
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    Jy.middleCols(model.yd_offset[i], mod.m()).noalias() =
        data.tree.Jcom.middleCols(model.v_offset[i], mod.n()) * data.modules[i].G;
  }
}

void inverseStatics(const HybridModel& model, HybridData& data, ConstVectorRef y, const ExternalForces* f_ext) {
  data.rhs.setZero();
  inverseDynamics(model, data, y, data.rhs, data.rhs, f_ext);
}

}  // namespace spindle
