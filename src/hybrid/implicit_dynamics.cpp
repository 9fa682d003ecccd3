#include "spindle/hybrid/implicit_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "implicit_twins.hpp"
#include "spindle/algorithms/crba.hpp"
#include "spindle/error.hpp"
#include "spindle/submechanisms/transmission.hpp"

namespace spindle {

namespace {

int indexIn(const std::vector<std::string>& v, const std::string& x) {
  const auto it = std::find(v.begin(), v.end(), x);
  return it == v.end() ? -1 : static_cast<int>(it - v.begin());
}

std::string who(const Submechanism& mod) { return "module '" + mod.spec().label() + "'"; }

bool isFreeFlyer(const Submechanism& mod) { return mod.nqy() != mod.m(); }

// Rank decisions of the QR of K_iᵀ, relative to its largest pivot. Redundant rows of planar loops
// give pivots at round-off (1e-16 relative); a mechanism within this of a singularity is
// treated as singular, as the explicit closures do.
constexpr double kRankThreshold = 1e-9;
// Redundant rows must agree with the others: residual relative to 1 + ‖k_i‖∞.
constexpr double kConsistencyTolerance = 1e-8;

// The transmission's coupling q_d = Σ_j G(d, j) y_j + offset_d as constraint rows.
void linearRows(const TransmissionModule& tr, ImplicitBlock& b, std::vector<std::string>& names,
                std::vector<double>& alphas, double alpha) {
  const ModuleSpec& spec = tr.spec();
  std::vector<int> indep;
  for (const std::string& y : spec.independent) indep.push_back(indexIn(spec.spanning_tree, y));
  std::vector<int> dep;
  for (int j = 0; j < tr.n(); ++j)
    if (std::find(indep.begin(), indep.end(), j) == indep.end()) dep.push_back(j);
  b.rows = static_cast<int>(dep.size());
  b.K_linear = MatrixX::Zero(b.rows, tr.n());
  b.offset = VectorX::Zero(b.rows);
  for (int r = 0; r < b.rows; ++r) {
    b.K_linear(r, dep[r]) = 1.0;
    for (std::size_t j = 0; j < indep.size(); ++j)
      b.K_linear(r, indep[j]) -= tr.jacobian()(dep[r], static_cast<int>(j));
    b.offset[r] = tr.offset()[dep[r]];
    names.push_back(spec.label() + ": transmission of " + spec.spanning_tree[dep[r]]);
    alphas.push_back(alpha);
  }
}

}  // namespace

ImplicitWorkspace::ImplicitWorkspace(const HybridModel& hm) {
  const int n = hm.n();
  const double alpha_default = ConstraintAxis().baumgarte;
  std::vector<double> alphas;
  block_of.assign(hm.moduleCount(), -1);
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    // ÿ is a selection of q̈ (see the file comment); say so loudly if a module breaks that.
    for (int j = 0; j < mod.m(); ++j) {
      int idx = j;
      if (!isFreeFlyer(mod)) {
        idx = indexIn(mod.spec().spanning_tree, mod.spec().independent[j]);
        if (idx < 0)
          throw ModelError(hm.submechanism_file, who(mod),
                           "independent joint '" + mod.spec().independent[j] +
                               "' is not a spanning-tree joint: the implicit dynamics needs y to be a selection of q");
      }
      y_index.push_back(hm.v_offset[i] + idx);
    }
    if (mod.isSerial()) continue;
    ImplicitBlock b;
    b.module = i;
    b.row = rows;
    const std::string label = mod.spec().label();
    if (const auto* tr = dynamic_cast<const TransmissionModule*>(&mod)) {
      linearRows(*tr, b, row_names, alphas, alpha_default);
    } else {
      if (const auto* num = dynamic_cast<const NumericalModule*>(&mod))
        b.cuts = std::shared_ptr<const NumericalModule>(hm.modules[i], num);
      else
        b.cuts = detail::cutJointTwin(mod, hm.submechanism_file);
      if (!b.cuts)
        throw ModelError(hm.submechanism_file, who(mod),
                         "type '" + mod.typeName() + "' has no implicit loop constraints (cut joints) in spindle");
      b.cut_state = b.cuts->createState();
      b.cut_rows = b.cuts->constraintRows();
      for (const LoopConstraintSpec& lc : b.cuts->spec().loop_constraints)
        for (const ConstraintAxis& ax : lc.axes) {
          alphas.push_back(ax.baumgarte);
          row_names.push_back(label + ": cut joint '" + lc.cut_joint + "' axis '" + ax.name + "'");
        }
      // The explicit closure holds these at their reference; the same constraint keeps the two
      // formulations describing one mechanism.
      b.held = b.cuts->heldJoints();
      for (int j : b.held) {
        alphas.push_back(alpha_default);
        row_names.push_back(label + ": joint '" + mod.spec().spanning_tree[j] + "' held at its reference");
      }
      b.rows = b.cut_rows + static_cast<int>(b.held.size());
    }
    if (b.rows == 0) continue;
    const int ni = mod.n();
    b.Kt = MatrixX::Zero(ni, b.rows);
    b.qr = Eigen::ColPivHouseholderQR<MatrixX>(ni, b.rows);
    b.qr.setThreshold(kRankThreshold);
    b.Q = MatrixX::Zero(ni, ni);
    b.hh_work = VectorX::Zero(ni);
    b.pk = VectorX::Zero(b.rows);
    rows += b.rows;
    block_of[i] = static_cast<int>(blocks.size());
    blocks.push_back(std::move(b));
  }
  phi = VectorX::Zero(rows);
  phid = VectorX::Zero(rows);
  k = VectorX::Zero(rows);
  K = MatrixX::Zero(rows, n);
  alpha = Eigen::Map<const VectorX>(alphas.data(), rows);
  tau = VectorX::Zero(n);
  qdd_p = VectorX::Zero(n);
  bias = VectorX::Zero(n);
  MZ = MatrixX::Zero(n, hm.m);
  H = MatrixX::Zero(hm.m, hm.m);
  rhs = VectorX::Zero(hm.m);
  // Sized by a factorisation, not by assigning LLT(size): that constructor leaves the info field
  // uninitialised, and the move assignment reads it (UBSan: invalid enum value).
  H_llt.compute(MatrixX::Identity(hm.m, hm.m));
  zero_m = VectorX::Zero(hm.m);
}

ImplicitWorkspace& implicitWorkspace(const HybridModel& hm, HybridData& hd) {
  if (!hd.implicit) hd.implicit = std::make_shared<ImplicitWorkspace>(hm);
  return *hd.implicit;
}

const ImplicitWorkspace& loopConstraints(const HybridModel& hm, HybridData& hd, ConstVectorRef q, ConstVectorRef qd) {
  if (q.size() != hm.tree.nq || qd.size() != hm.n())
    throw Error(hm.submechanism_file, "q/q̇",
                "expected " + std::to_string(hm.tree.nq) + " positions and " + std::to_string(hm.n()) +
                    " velocities of the spanning tree");
  ImplicitWorkspace& ws = implicitWorkspace(hm, hd);
  for (ImplicitBlock& b : ws.blocks) {
    const Submechanism& mod = *hm.modules[b.module];
    const int v0 = hm.v_offset[b.module], ni = mod.n();
    const auto qi = q.segment(hm.q_offset[b.module], ni);
    const auto qdi = qd.segment(v0, ni);
    auto Kb = ws.K.block(b.row, v0, b.rows, ni);
    auto phi = ws.phi.segment(b.row, b.rows);
    auto k = ws.k.segment(b.row, b.rows);
    if (b.cuts) {
      b.cuts->constraints(qi, qdi, b.cut_state, phi.head(b.cut_rows), Kb.topRows(b.cut_rows), k.head(b.cut_rows));
      for (std::size_t h = 0; h < b.held.size(); ++h) {
        const int r = b.cut_rows + static_cast<int>(h);
        Kb.row(r).setZero();
        Kb(r, b.held[h]) = 1.0;
        phi[r] = qi[b.held[h]];
        k[r] = 0.0;
      }
    } else {
      Kb = b.K_linear;
      phi.noalias() = b.K_linear * qi;
      phi -= b.offset;
      k.setZero();
    }
    ws.phid.segment(b.row, b.rows).noalias() = Kb * qdi;
  }
  // Baumgarte: φ̈ + 2α φ̇ + α² φ = 0 row by row.
  ws.k.array() -= 2.0 * ws.alpha.array() * ws.phid.array() + ws.alpha.array().square() * ws.phi.array();
  return ws;
}

void forwardDynamicsImplicitTree(const HybridModel& hm, HybridData& hd, ConstVectorRef q, ConstVectorRef qd,
                                 ConstVectorRef tau, const ExternalForces* f_ext) {
  if (tau.size() != hm.n())
    throw Error(hm.submechanism_file, "τ", "expected " + std::to_string(hm.n()) + " spanning-tree forces");
  ImplicitWorkspace& ws = implicitWorkspace(hm, hd);
  ws.tau = tau;
  loopConstraints(hm, hd, q, qd);
  hd.q = q;
  hd.qd = qd;
  const MatrixX& M = crba(hm.tree, hd.tree, hd.q);

  // Per module: K_iᵀ P = Q R; q̈_p = Q₁ R₁₁⁻ᵀ (Pᵀk)₁ solves K_i q̈ = k_i, Z_i = Q₂ spans null(K_i).
  ws.qdd_p.setZero();
  for (ImplicitBlock& b : ws.blocks) {
    const Submechanism& mod = *hm.modules[b.module];
    const int v0 = hm.v_offset[b.module], ni = mod.n();
    b.Kt = ws.K.block(b.row, v0, b.rows, ni).transpose();
    b.qr.compute(b.Kt);
    const int r = static_cast<int>(b.qr.rank());
    if (r != ni - mod.m() || !b.Kt.allFinite())
      throw NumericalError(hm.submechanism_file, who(mod),
                           "the loop-constraint Jacobian K has rank " + std::to_string(r) +
                               ", expected n - m = " + std::to_string(ni - mod.m()) +
                               " (a singular configuration, or the cut joints do not describe the mechanism)");
    b.qr.householderQ().evalTo(b.Q, b.hh_work);
    const auto& perm = b.qr.colsPermutation().indices();
    for (int j = 0; j < b.rows; ++j) b.pk[j] = ws.k[b.row + perm[j]];
    auto x = b.pk.head(r);
    const auto R = b.qr.matrixQR().topLeftCorner(r, r).triangularView<Eigen::Upper>();
    R.transpose().solveInPlace(x);
    const double scale = 1.0 + ws.k.segment(b.row, b.rows).cwiseAbs().maxCoeff();
    for (int j = r; j < b.rows; ++j) {
      const double residual = b.pk[j] - b.qr.matrixQR().col(j).head(r).dot(x);
      if (!(std::abs(residual) <= kConsistencyTolerance * scale))
        throw NumericalError(hm.submechanism_file, who(mod),
                             "redundant loop constraint (" + ws.row_names[b.row + perm[j]] +
                                 ") contradicts the others: residual " + std::to_string(residual));
    }
    ws.qdd_p.segment(v0, ni).noalias() = b.Q.leftCols(r) * x;
  }

  // Zᵀ(τ − C − M q̈_p), with RNEA at q̈_p giving M q̈_p + C q̇ + g − Jᵀ W in one pass.
  ws.bias = rnea(hm.tree, hd.tree, hd.q, hd.qd, ws.qdd_p, f_ext);
  ws.tau -= ws.bias;
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    const int v0 = hm.v_offset[i], ni = mod.n(), y0 = hm.yd_offset[i], mi = mod.m();
    if (ws.block_of[i] < 0) {
      ws.MZ.middleCols(y0, mi) = M.middleCols(v0, ni);
      ws.rhs.segment(y0, mi) = ws.tau.segment(v0, ni);
    } else {
      const auto Z = ws.blocks[ws.block_of[i]].Q.rightCols(mi);
      ws.MZ.middleCols(y0, mi).noalias() = M.middleCols(v0, ni) * Z;
      ws.rhs.segment(y0, mi).noalias() = Z.transpose() * ws.tau.segment(v0, ni);
    }
  }
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    const int v0 = hm.v_offset[i], ni = mod.n(), y0 = hm.yd_offset[i], mi = mod.m();
    if (ws.block_of[i] < 0)
      ws.H.middleRows(y0, mi) = ws.MZ.middleRows(v0, ni);
    else
      ws.H.middleRows(y0, mi).noalias() =
          ws.blocks[ws.block_of[i]].Q.rightCols(mi).transpose() * ws.MZ.middleRows(v0, ni);
  }
  ws.H_llt.compute(ws.H);
  if (ws.H_llt.info() != Eigen::Success)
    throw NumericalError(hm.submechanism_file, "implicit forward dynamics",
                         "the constrained mass matrix ZᵀMZ is not positive definite");
  ws.H_llt.solveInPlace(ws.rhs);

  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    const int v0 = hm.v_offset[i], ni = mod.n(), y0 = hm.yd_offset[i], mi = mod.m();
    auto qdd = hd.qdd.segment(v0, ni);
    if (ws.block_of[i] < 0) {
      qdd = ws.rhs.segment(y0, mi);
    } else {
      qdd = ws.qdd_p.segment(v0, ni);
      qdd.noalias() += ws.blocks[ws.block_of[i]].Q.rightCols(mi) * ws.rhs.segment(y0, mi);
    }
    for (int r = 0; r < mod.p(); ++r) {
      const int a = v0 + mod.activeIndex()[r];
      const int u = hm.u_offset[i] + r;
      hd.u[u] = hd.q[hm.q_offset[i] + mod.activeIndex()[r]];
      hd.ud[u] = hd.qd[a];
      hd.udd[u] = hd.qdd[a];
    }
    if (isFreeFlyer(mod)) {
      hd.y.segment(hm.y_offset[i], mod.nqy()) = hd.q.segment(hm.q_offset[i], mod.nq());
    } else {
      for (int j = 0; j < mi; ++j) hd.y[hm.y_offset[i] + j] = hd.q[hm.q_offset[i] + (ws.y_index[y0 + j] - v0)];
    }
  }
  for (int j = 0; j < hm.m; ++j) {
    hd.yd[j] = hd.qd[ws.y_index[j]];
    hd.ydd[j] = hd.qdd[ws.y_index[j]];
  }
}

void forwardDynamicsImplicit(const HybridModel& hm, HybridData& hd, ConstVectorRef y, ConstVectorRef yd,
                             ConstVectorRef tau_u, const ExternalForces* f_ext) {
  if (tau_u.size() != hm.p)
    throw Error(hm.submechanism_file, "τ_u", "expected " + std::to_string(hm.p) + " actuator forces");
  ImplicitWorkspace& ws = implicitWorkspace(hm, hd);
  hd.tau_u = tau_u;
  systemState(hm, hd, y, yd, ws.zero_m);
  hd.tau.setZero();
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    for (int r = 0; r < mod.p(); ++r) hd.tau[hm.v_offset[i] + mod.activeIndex()[r]] += hd.tau_u[hm.u_offset[i] + r];
  }
  forwardDynamicsImplicitTree(hm, hd, hd.q, hd.qd, hd.tau, f_ext);
}

void forwardDynamicsImplicitIndependent(const HybridModel& hm, HybridData& hd, ConstVectorRef y, ConstVectorRef yd,
                                        ConstVectorRef tau_y, const ExternalForces* f_ext) {
  if (tau_y.size() != hm.m) throw Error(hm.submechanism_file, "τ_y", "expected " + std::to_string(hm.m) + " forces");
  ImplicitWorkspace& ws = implicitWorkspace(hm, hd);
  hd.tau_y = tau_y;
  systemState(hm, hd, y, yd, ws.zero_m);
  hd.tau.setZero();
  for (int j = 0; j < hm.m; ++j) hd.tau[ws.y_index[j]] += hd.tau_y[j];
  forwardDynamicsImplicitTree(hm, hd, hd.q, hd.qd, hd.tau, f_ext);
}

}  // namespace spindle
