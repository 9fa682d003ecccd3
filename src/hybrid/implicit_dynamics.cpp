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
  for (int j = 0; j < tr.n(); ++j) {
    if (std::find(indep.begin(), indep.end(), j) == indep.end()) dep.push_back(j);
  }
  b.rows = static_cast<int>(dep.size());
  b.K_linear = MatrixX::Zero(b.rows, tr.n());
  b.offset = VectorX::Zero(b.rows);
  for (int r = 0; r < b.rows; ++r) {
    b.K_linear(r, dep[r]) = 1.0;
    for (std::size_t j = 0; j < indep.size(); ++j) {
      b.K_linear(r, indep[j]) -= tr.jacobian()(dep[r], static_cast<int>(j));
    }
    b.offset[r] = tr.offset()[dep[r]];
    names.push_back(spec.label() + ": transmission of " + spec.spanning_tree[dep[r]]);
    alphas.push_back(alpha);
  }
}

// The spanning-tree velocity index of each of module i's independent joints, appended to y_index.
// ÿ is a selection of q̈ (see the file comment); say so loudly if a module breaks that.
void appendIndependentIndices(const HybridModel& model, int i, std::vector<int>& y_index) {
  const Submechanism& mod = *model.modules[i];
  for (int j = 0; j < mod.m(); ++j) {
    int idx = j;
    if (!isFreeFlyer(mod)) {
      idx = indexIn(mod.spec().spanning_tree, mod.spec().independent[j]);
      if (idx < 0) {
        throw ModelError(model.submechanism_file, who(mod),
                         "independent joint '" + mod.spec().independent[j] +
                             "' is not a spanning-tree joint: the implicit dynamics needs y to be a selection of q");
      }
    }
    y_index.push_back(model.v_offset[i] + idx);
  }
}

// The cut-joint constraint rows of the closed-loop module i (its own, for a NUMERICAL module; an
// analytical type's twin otherwise), plus a row per joint the closure holds at its reference.
void cutJointRows(const HybridModel& model, int i, ImplicitBlock& b, std::vector<std::string>& names,
                  std::vector<double>& alphas, double alpha) {
  const Submechanism& mod = *model.modules[i];
  const std::string label = mod.spec().label();
  if (const auto* num = dynamic_cast<const NumericalModule*>(&mod)) {
    b.cuts = std::shared_ptr<const NumericalModule>(model.modules[i], num);
  } else {
    b.cuts = detail::cutJointTwin(mod, model.submechanism_file);
  }
  if (!b.cuts) {
    throw ModelError(model.submechanism_file, who(mod),
                     "type '" + mod.typeName() + "' has no implicit loop constraints (cut joints) in spindle");
  }
  b.cut_state = b.cuts->createState();
  b.cut_rows = b.cuts->constraintRows();
  for (const LoopConstraintSpec& lc : b.cuts->spec().loop_constraints) {
    for (const ConstraintAxis& ax : lc.axes) {
      alphas.push_back(ax.baumgarte);
      names.push_back(label + ": cut joint '" + lc.cut_joint + "' axis '" + ax.name + "'");
    }
  }
  // The explicit closure holds these at their reference; the same constraint keeps the two
  // formulations describing one mechanism.
  b.held = b.cuts->heldJoints();
  for (int j : b.held) {
    alphas.push_back(alpha);
    names.push_back(label + ": joint '" + mod.spec().spanning_tree[j] + "' held at its reference");
  }
  b.rows = b.cut_rows + static_cast<int>(b.held.size());
}

}  // namespace

ImplicitWorkspace::ImplicitWorkspace(const HybridModel& model) {
  const int n = model.n();
  const double alpha_default = ConstraintAxis().baumgarte;
  std::vector<double> alphas;
  block_of.assign(model.moduleCount(), -1);
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    appendIndependentIndices(model, i, y_index);
    if (mod.isSerial()) continue;
    ImplicitBlock b;
    b.module = i;
    b.row = rows;
    if (const auto* tr = dynamic_cast<const TransmissionModule*>(&mod)) {
      linearRows(*tr, b, row_names, alphas, alpha_default);
    } else {
      cutJointRows(model, i, b, row_names, alphas, alpha_default);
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
  MZ = MatrixX::Zero(n, model.m);
  H = MatrixX::Zero(model.m, model.m);
  rhs = VectorX::Zero(model.m);
  // Sized by a factorisation, not by assigning LLT(size): that constructor leaves the info field
  // uninitialised, and the move assignment reads it (UBSan: invalid enum value).
  H_llt.compute(MatrixX::Identity(model.m, model.m));
  zero_m = VectorX::Zero(model.m);
}

ImplicitWorkspace& implicitWorkspace(const HybridModel& model, HybridData& data) {
  if (!data.implicit) data.implicit = std::make_shared<ImplicitWorkspace>(model);
  return *data.implicit;
}

const ImplicitWorkspace& loopConstraints(const HybridModel& model, HybridData& data, ConstVectorRef q,
                                         ConstVectorRef qd) {
  if (q.size() != model.tree.nq || qd.size() != model.n()) {
    throw Error(model.submechanism_file, "q/q̇",
                "expected " + std::to_string(model.tree.nq) + " positions and " + std::to_string(model.n()) +
                    " velocities of the spanning tree");
  }
  ImplicitWorkspace& ws = implicitWorkspace(model, data);
  for (ImplicitBlock& b : ws.blocks) {
    const Submechanism& mod = *model.modules[b.module];
    const int v0 = model.v_offset[b.module];
    const int ni = mod.n();
    const auto qi = q.segment(model.q_offset[b.module], ni);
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

namespace {

// One module's block of the null-space method: K_iᵀ P = Q R; q̈_p = Q₁ R₁₁⁻ᵀ (Pᵀk)₁ solves
// K_i q̈ = k_i (into ws.qdd_p), Z_i = Q₂ spans null(K_i). Checks the rank and that redundant rows
// agree with the others.
void nullSpaceBlock(const HybridModel& model, ImplicitWorkspace& ws, ImplicitBlock& b) {
  const Submechanism& mod = *model.modules[b.module];
  const int v0 = model.v_offset[b.module];
  const int ni = mod.n();
  b.Kt = ws.K.block(b.row, v0, b.rows, ni).transpose();
  b.qr.compute(b.Kt);
  const int r = static_cast<int>(b.qr.rank());
  if (r != ni - mod.m() || !b.Kt.allFinite()) {
    throw NumericalError(model.submechanism_file, who(mod),
                         "the loop-constraint Jacobian K has rank " + std::to_string(r) +
                             ", expected n - m = " + std::to_string(ni - mod.m()) +
                             " (a singular configuration, or the cut joints do not describe the mechanism)");
  }
  b.qr.householderQ().evalTo(b.Q, b.hh_work);
  const auto& perm = b.qr.colsPermutation().indices();
  for (int j = 0; j < b.rows; ++j) b.pk[j] = ws.k[b.row + perm[j]];
  auto x = b.pk.head(r);
  const auto R = b.qr.matrixQR().topLeftCorner(r, r).triangularView<Eigen::Upper>();
  R.transpose().solveInPlace(x);
  const double scale = 1.0 + ws.k.segment(b.row, b.rows).cwiseAbs().maxCoeff();
  for (int j = r; j < b.rows; ++j) {
    const double residual = b.pk[j] - b.qr.matrixQR().col(j).head(r).dot(x);
    if (!(std::abs(residual) <= kConsistencyTolerance * scale)) {
      throw NumericalError(model.submechanism_file, who(mod),
                           "redundant loop constraint (" + ws.row_names[b.row + perm[j]] +
                               ") contradicts the others: residual " + std::to_string(residual));
    }
  }
  ws.qdd_p.segment(v0, ni).noalias() = b.Q.leftCols(r) * x;
}

// q̈ = q̈_p + Z w from the solution w in ws.rhs, then its selections ü, ÿ (and u, y, u̇, ẏ from q, q̇).
void storeAccelerations(const HybridModel& model, HybridData& data, const ImplicitWorkspace& ws) {
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    const int v0 = model.v_offset[i];
    const int ni = mod.n();
    const int y0 = model.yd_offset[i];
    const int mi = mod.m();
    auto qdd = data.qdd.segment(v0, ni);
    if (ws.block_of[i] < 0) {
      qdd = ws.rhs.segment(y0, mi);
    } else {
      qdd = ws.qdd_p.segment(v0, ni);
      qdd.noalias() += ws.blocks[ws.block_of[i]].Q.rightCols(mi) * ws.rhs.segment(y0, mi);
    }
    for (int r = 0; r < mod.p(); ++r) {
      const int a = v0 + mod.activeIndex()[r];
      const int u = model.u_offset[i] + r;
      data.u[u] = data.q[model.q_offset[i] + mod.activeIndex()[r]];
      data.ud[u] = data.qd[a];
      data.udd[u] = data.qdd[a];
    }
    if (isFreeFlyer(mod)) {
      data.y.segment(model.y_offset[i], mod.nqy()) = data.q.segment(model.q_offset[i], mod.nq());
    } else {
      for (int j = 0; j < mi; ++j) {
        data.y[model.y_offset[i] + j] = data.q[model.q_offset[i] + (ws.y_index[y0 + j] - v0)];
      }
    }
  }
  for (int j = 0; j < model.m; ++j) {
    data.yd[j] = data.qd[ws.y_index[j]];
    data.ydd[j] = data.qdd[ws.y_index[j]];
  }
}

}  // namespace

void forwardDynamicsImplicitTree(const HybridModel& model, HybridData& data, ConstVectorRef q, ConstVectorRef qd,
                                 ConstVectorRef tau, const ExternalForces* f_ext) {
  if (tau.size() != model.n()) {
    throw Error(model.submechanism_file, "τ", "expected " + std::to_string(model.n()) + " spanning-tree forces");
  }
  ImplicitWorkspace& ws = implicitWorkspace(model, data);
  ws.tau = tau;
  loopConstraints(model, data, q, qd);
  data.q = q;
  data.qd = qd;
  const MatrixX& M = crba(model.tree, data.tree, data.q);

  // Per module: the particular solution q̈_p and the null-space basis Z_i.
  ws.qdd_p.setZero();
  for (ImplicitBlock& b : ws.blocks) nullSpaceBlock(model, ws, b);

  // Zᵀ(τ − C − M q̈_p), with RNEA at q̈_p giving M q̈_p + C q̇ + g − Jᵀ W in one pass.
  ws.bias = rnea(model.tree, data.tree, data.q, data.qd, ws.qdd_p, f_ext);
  ws.tau -= ws.bias;
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    const int v0 = model.v_offset[i];
    const int ni = mod.n();
    const int y0 = model.yd_offset[i];
    const int mi = mod.m();
    if (ws.block_of[i] < 0) {
      ws.MZ.middleCols(y0, mi) = M.middleCols(v0, ni);
      ws.rhs.segment(y0, mi) = ws.tau.segment(v0, ni);
    } else {
      const auto Z = ws.blocks[ws.block_of[i]].Q.rightCols(mi);
      ws.MZ.middleCols(y0, mi).noalias() = M.middleCols(v0, ni) * Z;
      ws.rhs.segment(y0, mi).noalias() = Z.transpose() * ws.tau.segment(v0, ni);
    }
  }
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    const int v0 = model.v_offset[i];
    const int ni = mod.n();
    const int y0 = model.yd_offset[i];
    const int mi = mod.m();
    if (ws.block_of[i] < 0) {
      ws.H.middleRows(y0, mi) = ws.MZ.middleRows(v0, ni);
    } else {
      ws.H.middleRows(y0, mi).noalias() =
          ws.blocks[ws.block_of[i]].Q.rightCols(mi).transpose() * ws.MZ.middleRows(v0, ni);
    }
  }
  ws.H_llt.compute(ws.H);
  if (ws.H_llt.info() != Eigen::Success) {
    throw NumericalError(model.submechanism_file, "implicit forward dynamics",
                         "the constrained mass matrix ZᵀMZ is not positive definite");
  }
  ws.H_llt.solveInPlace(ws.rhs);
  storeAccelerations(model, data, ws);
}

void forwardDynamicsImplicit(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                             ConstVectorRef tau_u, const ExternalForces* f_ext) {
  if (tau_u.size() != model.p) {
    throw Error(model.submechanism_file, "τ_u", "expected " + std::to_string(model.p) + " actuator forces");
  }
  ImplicitWorkspace& ws = implicitWorkspace(model, data);
  data.tau_u = tau_u;
  systemState(model, data, y, yd, ws.zero_m);
  data.tau.setZero();
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    for (int r = 0; r < mod.p(); ++r) {
      data.tau[model.v_offset[i] + mod.activeIndex()[r]] += data.tau_u[model.u_offset[i] + r];
    }
  }
  forwardDynamicsImplicitTree(model, data, data.q, data.qd, data.tau, f_ext);
}

void forwardDynamicsImplicitIndependent(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                                        ConstVectorRef tau_y, const ExternalForces* f_ext) {
  if (tau_y.size() != model.m) {
    throw Error(model.submechanism_file, "τ_y", "expected " + std::to_string(model.m) + " forces");
  }
  ImplicitWorkspace& ws = implicitWorkspace(model, data);
  data.tau_y = tau_y;
  systemState(model, data, y, yd, ws.zero_m);
  data.tau.setZero();
  for (int j = 0; j < model.m; ++j) data.tau[ws.y_index[j]] += data.tau_y[j];
  forwardDynamicsImplicitTree(model, data, data.q, data.qd, data.tau, f_ext);
}

}  // namespace spindle
