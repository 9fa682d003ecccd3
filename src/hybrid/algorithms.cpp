#include "spindle/hybrid/algorithms.hpp"

#include <algorithm>
#include <string>

#include "small_inverse.hpp"
#include "spindle/algorithms/center_of_mass.hpp"
#include "spindle/algorithms/crba.hpp"
#include "spindle/algorithms/jacobian.hpp"
#include "spindle/error.hpp"

namespace spindle {

namespace {

// G_u,i⁻¹ (or, for redundant actuation p > m, the pseudo-inverse (G_uᵀG_u)⁻¹G_uᵀ) of every
// actuated module into hd.Gu_solve, rejecting actuation singularities.
void factorActuatorJacobians(const HybridModel& hm, HybridData& hd) {
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    if (mod.p() == 0) continue;
    const MatrixX& Gu = hd.modules[i].Gu;
    double rc = 0.0;
    if (mod.p() == mod.m()) {
      rc = detail::invertSmall(Gu, hd.Gu_solve[i], hd.Gu_work[i]);
    } else {
      hd.Gu_normal[i].noalias() = Gu.transpose() * Gu;
      rc = detail::invertSmall(hd.Gu_normal[i], hd.Gu_normal_inv[i], hd.Gu_work[i]);
      hd.Gu_solve[i].noalias() = hd.Gu_normal_inv[i] * Gu.transpose();
    }
    // A relative condition number cannot see a 1×1 G_u go to zero: also compare G_u⁻¹ with the
    // scale of the module's own G (the lambda's dead centre has G_u → 0 while G stays finite).
    const double inv_norm = hd.Gu_solve[i].cwiseAbs().colwise().sum().maxCoeff();
    const double g_scale = std::max(1.0, hd.modules[i].G.cwiseAbs().maxCoeff());
    if (!(rc > 1e-12) || !(inv_norm * g_scale * 1e-6 < 1.0)) {
      throw NumericalError(hm.submechanism_file, "module '" + mod.spec().label() + "'",
                           "actuator Jacobian G_u is singular (reciprocal condition " + std::to_string(rc) +
                               ", |G_u^-1| = " + std::to_string(inv_norm) +
                               "): the actuators cannot hold or move the mechanism here");
    }
  }
}

// τ_u,i = G_u,i⁻ᵀ τ_y,i; for redundant actuation the minimum-norm forces G_u (G_uᵀG_u)⁻¹ τ_y
// (the pseudo-inverse of the book's footnote to eq. 7.39).
void actuatorForces(const HybridModel& hm, HybridData& hd) {
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    if (mod.p() == 0) continue;
    hd.tau_u.segment(hm.u_offset[i], mod.p()).noalias() =
        hd.Gu_solve[i].transpose() * hd.tau_y.segment(hm.yd_offset[i], mod.m());
  }
}

// X ← X G_u,i⁻¹ for a block X with m_i columns, through the preallocated workspace.
template <typename Block>
void rightSolveGu(HybridData& hd, int i, int mi, Block&& X) {
  auto b = hd.W1.topLeftCorner(X.rows(), mi);
  b.noalias() = X * hd.Gu_solve[i];
  X = b;
}

// ẏ_i = G_u,i⁻¹ x for an actuated module (x has p entries; least squares if p > m).
template <typename X, typename Y>
void solveActuated(HybridData& hd, int i, const X& x, Y&& out) {
  out.noalias() = hd.Gu_solve[i] * x;
}

void closeLoops(const HybridModel& hm, HybridData& hd, ConstVectorRef y, ConstVectorRef yd) {
  if (y.size() != hm.nqy || yd.size() != hm.m) {
    throw Error(hm.submechanism_file, "y/ẏ",
                "expected " + std::to_string(hm.nqy) + " positions and " + std::to_string(hm.m) + " velocities");
  }
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    ModuleState& s = hd.modules[i];
    mod.closure(y.segment(hm.y_offset[i], mod.nqy()), yd.segment(hm.yd_offset[i], mod.m()), s);
    hd.q.segment(hm.q_offset[i], mod.nq()) = s.q;
  }
  hd.y = y;
  hd.yd = yd;
}

// q̇ = G ẏ, q̈ = G ÿ + g, u = Q q and derivatives, block by block.
void propagate(const HybridModel& hm, HybridData& hd, ConstVectorRef ydd) {
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    const ModuleState& s = hd.modules[i];
    const auto ydi = hd.yd.segment(hm.yd_offset[i], mod.m());
    const auto yddi = ydd.segment(hm.yd_offset[i], mod.m());
    auto qd = hd.qd.segment(hm.v_offset[i], mod.n());
    auto qdd = hd.qdd.segment(hm.v_offset[i], mod.n());
    qd.noalias() = s.G * ydi;
    qdd.noalias() = s.G * yddi;
    qdd += s.g;
    for (int r = 0; r < mod.p(); ++r) {
      const int a = mod.activeIndex()[r];
      hd.u[hm.u_offset[i] + r] = s.q[a];
      hd.ud[hm.u_offset[i] + r] = qd[a];
      hd.udd[hm.u_offset[i] + r] = qdd[a];
    }
  }
  hd.ydd = ydd;
}

// τ_y = Gᵀ τ block by block.
void projectToIndependent(const HybridModel& hm, HybridData& hd, const VectorX& tau, VectorX& tau_y) {
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    tau_y.segment(hm.yd_offset[i], mod.m()).noalias() =
        hd.modules[i].G.transpose() * tau.segment(hm.v_offset[i], mod.n());
  }
}

// H_y = Gᵀ M G from data.tree.M, using only the blocks of G.
void assembleHy(const HybridModel& hm, HybridData& hd) {
  const MatrixX& M = hd.tree.M;
  for (int j = 0; j < hm.moduleCount(); ++j) {
    const Submechanism& mj = *hm.modules[j];
    hd.MG.middleCols(hm.yd_offset[j], mj.m()).noalias() = M.middleCols(hm.v_offset[j], mj.n()) * hd.modules[j].G;
  }
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mi = *hm.modules[i];
    hd.Hy.middleRows(hm.yd_offset[i], mi.m()).noalias() =
        hd.modules[i].G.transpose() * hd.MG.middleRows(hm.v_offset[i], mi.n());
  }
}

void solveForwardDynamics(const HybridModel& hm, HybridData& hd, ConstVectorRef y, ConstVectorRef yd,
                          const ExternalForces* f_ext) {
  closeLoops(hm, hd, y, yd);
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    hd.qd.segment(hm.v_offset[i], mod.n()).noalias() = hd.modules[i].G * yd.segment(hm.yd_offset[i], mod.m());
    hd.qdd.segment(hm.v_offset[i], mod.n()) = hd.modules[i].g;  // q̈ at ÿ = 0
  }
  crba(hm.tree, hd.tree, hd.q);
  assembleHy(hm, hd);
  // RNEA at ÿ = 0 gives C q̇ + g(q) + M g − Jᵀ W_ext in one pass.
  hd.tmp_n = rnea(hm.tree, hd.tree, hd.q, hd.qd, hd.qdd, f_ext);
  projectToIndependent(hm, hd, hd.tmp_n, hd.bias_y);
  hd.Hy_llt.compute(hd.Hy);
  if (hd.Hy_llt.info() != Eigen::Success) {
    throw NumericalError(hm.submechanism_file, "forward dynamics",
                         "the independent-joint mass matrix GᵀMG is not positive definite");
  }
  hd.rhs = hd.tau_y - hd.bias_y;
  hd.Hy_llt.solveInPlace(hd.rhs);
  propagate(hm, hd, hd.rhs);
}

}  // namespace

void systemState(const HybridModel& hm, HybridData& hd, ConstVectorRef y, ConstVectorRef yd, ConstVectorRef ydd) {
  closeLoops(hm, hd, y, yd);
  propagate(hm, hd, ydd);
}

void forwardSystemState(const HybridModel& hm, HybridData& hd, ConstVectorRef u, ConstVectorRef ud,
                        ConstVectorRef udd) {
  if (u.size() != hm.p || ud.size() != hm.p || udd.size() != hm.p) {
    throw Error(hm.submechanism_file, "u", "expected " + std::to_string(hm.p) + " actuator values");
  }
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    if (mod.p() == 0) continue;
    ModuleState& s = hd.modules[i];
    mod.independentFromActuated(u.segment(hm.u_offset[i], mod.p()), s);
    hd.y.segment(hm.y_offset[i], mod.nqy()) = s.y;
  }
  factorActuatorJacobians(hm, hd);
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    if (mod.p() == 0) continue;
    solveActuated(hd, i, ud.segment(hm.u_offset[i], mod.p()), hd.yd.segment(hm.yd_offset[i], mod.m()));
  }
  // g depends on ẏ: close once more with the velocities, then ÿ = G_u⁻¹ (ü − Q g).
  closeLoops(hm, hd, hd.y, hd.yd);
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    if (mod.p() == 0) continue;
    auto r = hd.tmp_p.head(mod.p());
    for (int k = 0; k < mod.p(); ++k) r[k] = udd[hm.u_offset[i] + k] - hd.modules[i].g[mod.activeIndex()[k]];
    solveActuated(hd, i, r, hd.ydd.segment(hm.yd_offset[i], mod.m()));
  }
  hd.rhs = hd.ydd;
  propagate(hm, hd, hd.rhs);
}

void inverseDynamics(const HybridModel& hm, HybridData& hd, ConstVectorRef y, ConstVectorRef yd, ConstVectorRef ydd,
                     const ExternalForces* f_ext) {
  systemState(hm, hd, y, yd, ydd);
  hd.tau = rnea(hm.tree, hd.tree, hd.q, hd.qd, hd.qdd, f_ext);
  projectToIndependent(hm, hd, hd.tau, hd.tau_y);
  factorActuatorJacobians(hm, hd);
  actuatorForces(hm, hd);
}

void actuatorForcesFromIndependent(const HybridModel& hm, HybridData& hd, ConstVectorRef tau_y) {
  hd.tau_y = tau_y;
  factorActuatorJacobians(hm, hd);
  actuatorForces(hm, hd);
}

void forwardDynamics(const HybridModel& hm, HybridData& hd, ConstVectorRef y, ConstVectorRef yd, ConstVectorRef tau_u,
                     const ExternalForces* f_ext) {
  if (tau_u.size() != hm.p)
    throw Error(hm.submechanism_file, "τ_u", "expected " + std::to_string(hm.p) + " actuator forces");
  closeLoops(hm, hd, y, yd);
  // τ_y = G_uᵀ τ_u: the actuators' power equals the independent joints' power.
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    auto ty = hd.tau_y.segment(hm.yd_offset[i], mod.m());
    if (mod.p() == 0) {
      ty.setZero();
    } else {
      ty.noalias() = hd.modules[i].Gu.transpose() * tau_u.segment(hm.u_offset[i], mod.p());
    }
  }
  hd.tau_u = tau_u;
  solveForwardDynamics(hm, hd, y, yd, f_ext);
}

void forwardDynamicsIndependent(const HybridModel& hm, HybridData& hd, ConstVectorRef y, ConstVectorRef yd,
                                ConstVectorRef tau_y, const ExternalForces* f_ext) {
  if (tau_y.size() != hm.m) throw Error(hm.submechanism_file, "τ_y", "expected " + std::to_string(hm.m) + " forces");
  hd.tau_y = tau_y;
  solveForwardDynamics(hm, hd, y, yd, f_ext);
}

const MatrixX& independentMassMatrix(const HybridModel& hm, HybridData& hd, ConstVectorRef y) {
  closeLoops(hm, hd, y, hd.yd.setZero());
  crba(hm.tree, hd.tree, hd.q);
  assembleHy(hm, hd);
  return hd.Hy;
}

const MatrixX& actuationMassMatrix(const HybridModel& hm, HybridData& hd, ConstVectorRef y) {
  independentMassMatrix(hm, hd, y);
  factorActuatorJacobians(hm, hd);
  // Hu = Tᵀ Hy T, T = blockdiag(1 or G_u,i⁻¹): first Hy T (columns), then Tᵀ (rows).
  hd.Hu = hd.Hy;
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    if (mod.p() == 0) continue;
    if (mod.p() != mod.m()) {
      throw ModelError(hm.submechanism_file, "module '" + mod.spec().label() + "'",
                       "the actuation-space inertia needs a square G_u (redundant actuation has no unique one)");
    }
    rightSolveGu(hd, i, mod.m(), hd.Hu.middleCols(hm.yd_offset[i], mod.m()));
  }
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    if (mod.p() == 0) continue;
    auto rows = hd.Hu.middleRows(hm.yd_offset[i], mod.m());
    auto b = hd.W2.topLeftCorner(mod.m(), hd.Hu.cols());
    b.noalias() = hd.Gu_solve[i].transpose() * rows;
    rows = b;
  }
  return hd.Hu;
}

void frameJacobianIndependent(const HybridModel& hm, HybridData& hd, int frame, ReferenceFrame ref,
                              Eigen::Ref<Matrix6X> Jy) {
  forwardKinematics(hm.tree, hd.tree, hd.q);
  frameJacobian(hm.tree, hd.tree, frame, ref, hd.tree.J);
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    Jy.middleCols(hm.yd_offset[i], mod.m()).noalias() = hd.tree.J.middleCols(hm.v_offset[i], mod.n()) * hd.modules[i].G;
  }
}

void frameJacobianActuation(const HybridModel& hm, HybridData& hd, int frame, ReferenceFrame ref,
                            Eigen::Ref<Matrix6X> Ju) {
  frameJacobianIndependent(hm, hd, frame, ref, Ju);
  factorActuatorJacobians(hm, hd);
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    if (mod.p() == 0) continue;
    if (mod.p() != mod.m()) {
      throw ModelError(hm.submechanism_file, "module '" + mod.spec().label() + "'",
                       "actuation-space Jacobian needs a square G_u");
    }
    rightSolveGu(hd, i, mod.m(), Ju.middleCols(hm.yd_offset[i], mod.m()));
  }
}

void comJacobianIndependent(const HybridModel& hm, HybridData& hd,
                            Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jy) {
  jacobianCenterOfMass(hm.tree, hd.tree, hd.q);
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    Jy.middleCols(hm.yd_offset[i], mod.m()).noalias() =
        hd.tree.Jcom.middleCols(hm.v_offset[i], mod.n()) * hd.modules[i].G;
  }
}

void inverseStatics(const HybridModel& hm, HybridData& hd, ConstVectorRef y, const ExternalForces* f_ext) {
  hd.rhs.setZero();
  inverseDynamics(hm, hd, y, hd.rhs, hd.rhs, f_ext);
}

}  // namespace spindle
