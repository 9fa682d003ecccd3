#include "spindle/submechanisms/numerical.hpp"

#include "module_geometry.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "spindle/algorithms/jacobian.hpp"
#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"

namespace spindle {

namespace {

using detail::indexOf;

std::vector<int> activeOf(const ModuleSpec& spec) {
  std::vector<int> idx;
  for (const std::string& a : spec.active) idx.push_back(indexOf(spec.spanning_tree, a));
  return idx;
}

int sizeOf(const ModuleSpec& s) { return static_cast<int>(s.spanning_tree.size()); }

// Normal-equation solver for the small, tall, full-column-rank systems of loop closure. Allocation
// free once sized; the LLT fails (and we report a singular configuration) when K loses rank.
struct LeastSquares {
  MatrixX A;  // rows × cols, filled by the caller
  MatrixX N;
  Eigen::LLT<MatrixX> llt;
  void resize(int rows, int cols) {
    A = MatrixX::Zero(rows, cols);
    N = MatrixX::Zero(cols, cols);
    // Sized by a factorisation: LLT(size) leaves its info field uninitialised, and assigning it
    // reads that field (UBSan: invalid enum value).
    llt.compute(MatrixX::Identity(cols, cols));
  }
  bool factor() {
    N.noalias() = A.transpose() * A;
    llt.compute(N);
    if (llt.info() != Eigen::Success) return false;
    // Reject near-singular K: the smallest pivot of the Cholesky factor measures σ_min(A).
    const double dmin = llt.matrixLLT().diagonal().minCoeff();
    const double dmax = llt.matrixLLT().diagonal().maxCoeff();
    return dmin > 1e-9 * std::max(1.0, dmax);
  }
  // x = A⁺ b for each column of b (in place in x, which must be cols × k).
  template <typename B, typename X>
  void solve(const B& b, X& x) const {
    x.noalias() = A.transpose() * b;
    llt.solveInPlace(x);
  }
};

}  // namespace

namespace {
// The unit b ⊥ c fixed in the successor for each constrained rotation axis c (unit) of a cut joint.
std::vector<Vector3> successorAxes(const std::vector<Vector3>& rot, const std::string& where) {
  auto orthogonalTo = [](const Vector3& c, const Vector3& e) { return Vector3((e - e.dot(c) * c).normalized()); };
  std::vector<Vector3> b_of(rot.size());
  if (rot.size() == 1) {
    const Vector3& cx = rot[0];
    const Vector3 f1 = std::abs(cx.z()) < 0.9 ? orthogonalTo(cx, Vector3::UnitZ()) : orthogonalTo(cx, Vector3::UnitY());
    b_of[0] = f1.cross(cx);
  } else if (rot.size() == 2) {
    const Vector3 f = rot[0].cross(rot[1]);
    if (f.norm() < 1e-9) throw ModelError("", where, "two rotational constraint axes are parallel");
    b_of[0] = b_of[1] = f.normalized();
    if (std::abs(rot[0].dot(rot[1])) > 1e-9) {
      throw ModelError("", where, "rotational constraint axes must be orthogonal");
    }
  } else {
    for (std::size_t j = 0; j < rot.size(); ++j) {
      const Vector3& cx = rot[j];
      b_of[j] = std::abs(cx.z()) < 0.9 ? orthogonalTo(cx, Vector3::UnitZ()) : orthogonalTo(cx, Vector3::UnitY());
    }
  }
  return b_of;
}

// Rotational rows of a cut joint (see the class comment): for each constrained axis c, a unit b ⊥ c
// fixed in the successor and a = c × b fixed in the predecessor, so φ = aᵀ R_rel b has
// φ̇ = cᵀ ω_rel at R_rel = 1.
void buildRows(const LoopConstraintSpec& lc, NumericalModule::Cut& c, const std::string& where) {
  std::vector<Vector3> rot;
  for (const ConstraintAxis& ax : lc.axes) {
    const Vector3 w = ax.axis.head<3>();
    const Vector3 v = ax.axis.tail<3>();
    if (w.norm() > 1e-12 && v.norm() > 1e-12) {
      throw ModelError("", where,
                       "constraint axis '" + ax.name + "' mixes rotation and translation; give them separately");
    }
    if (w.norm() > 1e-12) rot.push_back(w.normalized());
  }
  const std::vector<Vector3> b_of = successorAxes(rot, where);
  std::size_t r = 0;
  for (const ConstraintAxis& ax : lc.axes) {
    const Vector3 w = ax.axis.head<3>();
    const Vector3 v = ax.axis.tail<3>();
    if (w.norm() > 1e-12) {
      c.rotational.push_back(true);
      c.b.push_back(b_of[r]);
      c.a.push_back(rot[r].cross(b_of[r]));
      ++r;
    } else {
      if (v.norm() < 1e-12) throw ModelError("", where, "constraint axis '" + ax.name + "' is zero");
      c.rotational.push_back(false);
      c.a.push_back(v.normalized());
      c.b.emplace_back(Vector3::Zero());
    }
  }
}

}  // namespace

struct NumericalModule::Work final : ModuleWorkspace {
  explicit Work(const Model& m, int n, int rows, int n_dep, int n_nonactive)
      : data(m),
        q(VectorX::Zero(n)),
        qd(VectorX::Zero(n)),
        phi(VectorX::Zero(rows)),
        k(VectorX::Zero(rows)),
        qm(m.neutral()),
        vm(VectorX::Zero(m.nv)),
        Km(MatrixX::Zero(rows, m.nv)),
        K(MatrixX::Zero(rows, n)),
        Jp(6, m.nv),
        Js(6, m.nv),
        step(VectorX::Zero(std::max(n_dep, n_nonactive))),
        Ki(MatrixX::Zero(rows, 0)),
        Gd(MatrixX::Zero(n_dep, 0)),
        gd(VectorX::Zero(n_dep)),
        u_prev(VectorX::Zero(n)) {
    dep.resize(rows, n_dep);
    nonactive.resize(rows, n_nonactive);
  }
  Data data;
  VectorX q, qd, phi, k;  // module coordinates
  VectorX qm, vm;         // the same in the coordinates of the module model
  MatrixX Km;             // constraint Jacobian over all model coordinates
  MatrixX K;              // ... and over the module's joints
  Matrix6X Jp, Js;
  VectorX step;
  LeastSquares dep, nonactive;
  MatrixX Ki, Gd;
  VectorX gd;
  VectorX u_prev;
  double residual = 0.0;
};

NumericalModule::NumericalModule(const ModuleSpec& spec, const std::string& source, const std::string& tree_urdf,
                                 const NumericalOptions& options)
    : Submechanism(spec, sizeOf(spec), sizeOf(spec), static_cast<int>(spec.independent.size()),
                   static_cast<int>(spec.independent.size()), static_cast<int>(spec.loop_constraints.size()),
                   activeOf(spec)),
      source_(source),
      options_(options) {
  const std::string who = "module '" + spec.label() + "'";
  if (spec.loop_constraints.empty()) throw ModelError(source, who, "a NUMERICAL module needs loop_constraints");
  loadModel(tree_urdf, who);
  indexJoints(who);
  buildCuts(who);
  // The module must be assembled at q = 0 with a regular constraint Jacobian there.
  const ModuleState s = createState();
  const VectorX r = residual(s.q);
  if (r.cwiseAbs().maxCoeff() > 1e-6) {
    std::ostringstream msg;
    msg << "the module URDF is not assembled at q = 0 (constraint residual " << r.cwiseAbs().maxCoeff()
        << "); check predecessor/successor bodies";
    throw ModelError(urdf_, who, msg.str());
  }
  holdUndeterminedJoints(s.q, who);
}

void NumericalModule::loadModel(const std::string& tree_urdf, const std::string& who) {
  if (!spec().file_path.empty()) {
    UrdfOptions uo;
    uo.joint_order = spec().spanning_tree;
    urdf_ = spec().file_path;
    model_ = loadUrdf(urdf_, uo);
  } else if (!tree_urdf.empty()) {
    urdf_ = tree_urdf;
    model_ = loadUrdf(urdf_);
  } else {
    throw ModelError(source_, who, "a NUMERICAL module needs a file_path to its URDF");
  }
}

void NumericalModule::indexJoints(const std::string& who) {
  const ModuleSpec& spec = this->spec();
  for (const std::string& j : spec.spanning_tree) {
    const int b = model_.jointIndex(j);
    if (model_.joint_type[b] == JointType::Floating) {
      throw ModelError(urdf_, who, "free-flyer joints cannot be part of a NUMERICAL module");
    }
    model_q_.push_back(model_.idx_q[b]);
    model_v_.push_back(model_.idx_v[b]);
  }
  for (int a : activeIndex()) {
    if (a < 0) throw ModelError(source_, who, "an active joint is not in its spanning tree");
  }

  for (int k = 0; k < n(); ++k) {
    if (indexOf(spec.independent, spec.spanning_tree[k]) < 0) dep_idx_.push_back(k);
    if (std::find(activeIndex().begin(), activeIndex().end(), k) == activeIndex().end()) nonactive_idx_.push_back(k);
  }
  for (const std::string& y : spec.independent) {
    const int k = indexOf(spec.spanning_tree, y);
    if (k < 0) throw ModelError(source_, who, "independent joint '" + y + "' is not in its spanning tree");
    indep_idx_.push_back(k);
  }
}

void NumericalModule::buildCuts(const std::string& who) {
  // Cut frames from the module assembled at q = 0 (eqs. 18.1–18.4 with ᵖT_k = 1).
  Data d(model_);
  forwardKinematics(model_, d, model_.neutral());
  for (const LoopConstraintSpec& lc : spec().loop_constraints) {
    const std::string where = who + ": cut joint '" + lc.cut_joint + "'";
    const auto pf = model_.findFrame(lc.predecessor_body);
    const auto sf = model_.findFrame(lc.successor_body);
    if (!pf) throw ModelError(urdf_, where, "predecessor body '" + lc.predecessor_body + "' is not a link");
    if (!sf) throw ModelError(urdf_, where, "successor body '" + lc.successor_body + "' is not a link");
    if (lc.axes.empty()) throw ModelError(source_, where, "has no constraint axes");
    Cut c;
    c.pred_frame = *pf;
    c.succ_frame = *sf;
    c.succ_T_cut = framePlacement(model_, d, *sf).inverse() * framePlacement(model_, d, *pf);
    buildRows(lc, c, where);
    rows_ += static_cast<int>(lc.axes.size());
    cuts_.push_back(c);
  }
}

void NumericalModule::holdUndeterminedJoints(const VectorX& q0, const std::string& who) {
  // Dependent joints the constraints do not fix to first order (K_d loses rank at the reference:
  // e.g. HyPer-2's knee, whose out-of-plane cut joint only enters at second order) are held at
  // their reference position, the minimum-norm choice of HyRoDyn's assembly; the loops still
  // close exactly. Say so, because a genuinely under-constrained module would look the same.
  const ModuleSpec& spec = this->spec();
  const int nd = static_cast<int>(dep_idx_.size());
  Work w(model_, n(), rows_, nd, static_cast<int>(nonactive_idx_.size()));
  evaluate(w, q0, true);
  MatrixX Kd(rows_, nd);
  for (int j = 0; j < nd; ++j) Kd.col(j) = w.K.col(dep_idx_[j]);
  // An independent joint that no loop constrains cannot drive the actuators (K_i column zero):
  // the cut joints are on the wrong bodies.
  for (int j = 0; j < m(); ++j) {
    if (w.K.col(indep_idx_[j]).cwiseAbs().maxCoeff() < 1e-12) {
      throw ModelError(source_, who,
                       "independent joint '" + spec.independent[j] +
                           "' is in none of the module's loops (its column of the constraint Jacobian is zero); "
                           "check the cut joints' predecessor and successor bodies");
    }
  }
  Eigen::ColPivHouseholderQR<MatrixX> qr(Kd);
  qr.setThreshold(1e-9);
  const int rank = static_cast<int>(qr.rank());
  if (rank >= nd) return;
  std::vector<int> keep;
  keep.reserve(rank);
  for (int j = 0; j < rank; ++j) keep.push_back(dep_idx_[qr.colsPermutation().indices()[j]]);
  for (int j = rank; j < nd; ++j) {
    const int k = dep_idx_[qr.colsPermutation().indices()[j]];
    locked_idx_.push_back(k);
    notes_.push_back(who + ": joint '" + spec.spanning_tree[k] +
                     "' is not determined by the loop constraints at the reference configuration (rank " +
                     std::to_string(rank) + " for " + std::to_string(nd) +
                     " dependent joints); it is held at its reference position");
  }
  std::sort(keep.begin(), keep.end());
  dep_idx_ = keep;
  std::vector<int> nonactive;
  for (int k : nonactive_idx_) {
    if (std::find(locked_idx_.begin(), locked_idx_.end(), k) == locked_idx_.end()) nonactive.push_back(k);
  }
  nonactive_idx_ = nonactive;
}

ModuleState NumericalModule::createState() const {
  ModuleState s = Submechanism::createState();
  s.work = std::make_unique<Work>(model_, n(), rows_, static_cast<int>(dep_idx_.size()),
                                  static_cast<int>(nonactive_idx_.size()));
  auto& w = dynamic_cast<Work&>(*s.work);
  w.Ki.resize(rows_, m());
  w.Gd.resize(static_cast<int>(dep_idx_.size()), m());
  return s;
}

void NumericalModule::evaluate(Work& w, const VectorX& q, bool with_jacobian) const {
  for (int k = 0; k < n(); ++k) w.qm[model_q_[k]] = q[k];
  forwardKinematics(model_, w.data, w.qm);
  int row = 0;
  for (const Cut& c : cuts_) {
    const SE3 Tp = framePlacement(model_, w.data, c.pred_frame);
    const SE3 Ts = framePlacement(model_, w.data, c.succ_frame);
    const SE3 Tc = Ts * c.succ_T_cut;
    const Vector3 r = Tc.p - Tp.p;
    const Vector3 p_rel = Tp.R.transpose() * r;
    const Matrix3 R_rel = Tp.R.transpose() * Tc.R;
    const int na = static_cast<int>(c.a.size());
    for (int j = 0; j < na; ++j) w.phi[row + j] = c.rotational[j] ? c.a[j].dot(R_rel * c.b[j]) : c.a[j].dot(p_rel);
    if (with_jacobian) {
      frameJacobian(model_, w.data, c.pred_frame, ReferenceFrame::WorldAligned, w.Jp);
      frameJacobian(model_, w.data, c.succ_frame, ReferenceFrame::WorldAligned, w.Js);
      const Matrix3 rho = skew(Tc.p - Ts.p);
      const Matrix3 rx = skew(r);
      for (int col = 0; col < model_.nv; ++col) {
        const Vector3 wp = w.Jp.col(col).head<3>();
        const Vector3 vp = w.Jp.col(col).tail<3>();
        const Vector3 ws = w.Js.col(col).head<3>();
        const Vector3 vc = w.Js.col(col).tail<3>() - rho * ws;
        const Vector3 jw = Tp.R.transpose() * (ws - wp);            // ω_rel in the cut frame
        const Vector3 jv = Tp.R.transpose() * (vc - vp + rx * wp);  // d/dt p_rel
        for (int j = 0; j < na; ++j) {
          w.Km(row + j, col) = c.rotational[j] ? jw.dot((R_rel * c.b[j]).cross(c.a[j])) : c.a[j].dot(jv);
        }
      }
    }
    row += na;
  }
  if (with_jacobian) {
    for (int k = 0; k < n(); ++k) w.K.col(k) = w.Km.col(model_v_[k]);
  }
}

VectorX NumericalModule::residual(ConstVectorRef q) const {
  Work w(model_, n(), rows_, static_cast<int>(dep_idx_.size()), static_cast<int>(nonactive_idx_.size()));
  evaluate(w, q, false);
  return w.phi;
}

NumericalModule::Solve NumericalModule::newton(Work& w, const std::vector<int>& free_idx) const {
  LeastSquares& ls = (&free_idx == &dep_idx_) ? w.dep : w.nonactive;
  const int nf = static_cast<int>(free_idx.size());
  auto step = w.step.head(nf);
  for (int it = 0; it <= options_.max_iterations; ++it) {
    evaluate(w, w.q, true);
    w.residual = w.phi.cwiseAbs().maxCoeff();
    if (!std::isfinite(w.residual)) return Solve::Diverged;
    if (w.residual <= options_.tolerance) return Solve::Converged;
    for (int j = 0; j < nf; ++j) ls.A.col(j) = w.K.col(free_idx[j]);
    if (!ls.factor()) return Solve::Singular;
    ls.solve(w.phi, step);
    // A step this large leaves the neighbourhood of the start: treat it as a failure and let the
    // caller take a smaller piece, rather than land in another assembly mode.
    if (step.cwiseAbs().maxCoeff() > 0.5) return Solve::Diverged;
    for (int j = 0; j < nf; ++j) w.q[free_idx[j]] -= step[j];
  }
  return Solve::Diverged;
}

void NumericalModule::solveAlongPath(Work& w, const VectorX& q_start, const std::vector<int>& fixed_idx,
                                     ConstVectorRef from, ConstVectorRef to, const std::vector<int>& free_idx,
                                     const char* what) const {
  // Newton from the previous solution; if the step is too large for it, walk there in ever
  // smaller pieces, each warm-started from the last (continuation keeps the assembly mode).
  // Newton may jump to another assembly mode when the start is far away: take pieces of at most
  // 0.1 (rad or m) in the fixed coordinates from the start, and halve them while a piece fails.
  const int nfixed = static_cast<int>(fixed_idx.size());
  double span = 0.0;
  for (int j = 0; j < nfixed; ++j) {
    if (!std::isfinite(to[j])) {
      throw NumericalError(source_, "module '" + spec().label() + "'", std::string(what) + ": input is not finite");
    }
    span = std::max(span, std::abs(to[j] - from[j]));
  }
  // No mechanism moves 100 rad (or m) in its independent or actuated joints: refuse rather than walk.
  if (span > 100.0) {
    throw NumericalError(source_, "module '" + spec().label() + "'",
                         std::string(what) + ": target is " + std::to_string(span) +
                             " away from the previous solution, outside any workspace");
  }
  const int first = std::max(1, static_cast<int>(std::ceil(span / 0.1)));
  Solve result = Solve::Diverged;
  for (int pieces = first; pieces <= 64 * first; pieces *= 2) {
    w.q = q_start;
    for (int k = 1; k <= pieces; ++k) {
      const double t = static_cast<double>(k) / pieces;
      for (int j = 0; j < nfixed; ++j) w.q[fixed_idx[j]] = from[j] + t * (to[j] - from[j]);
      result = newton(w, free_idx);
      if (result != Solve::Converged) break;
    }
    if (result == Solve::Converged) return;
  }
  std::ostringstream msg;
  if (result == Solve::Singular) {
    msg << "singular constraint Jacobian while solving " << what << " (the mechanism is at or near a singularity)";
  } else {
    msg << "loop closure (" << what << ") did not converge: residual " << w.residual << " after "
        << options_.max_iterations << " Newton iterations with continuation (configuration outside the workspace?)";
  }
  throw NumericalError(source_, "module '" + spec().label() + "'", msg.str());
}

void NumericalModule::constraintBias(Work& w) const {
  for (int k = 0; k < n(); ++k) w.vm[model_v_[k]] = w.qd[k];
  // One kinematics pass at q̈ = 0 gives every frame's velocity and bias acceleration.
  forwardKinematicsBias(model_, w.data, w.qm, w.vm);
  int row = 0;
  for (const Cut& c : cuts_) {
    const Motion ap = frameAcceleration(model_, w.data, c.pred_frame, ReferenceFrame::WorldAligned);
    const Motion vp = frameVelocity(model_, w.data, c.pred_frame, ReferenceFrame::WorldAligned);
    const Motion as = frameAcceleration(model_, w.data, c.succ_frame, ReferenceFrame::WorldAligned);
    const Motion vs = frameVelocity(model_, w.data, c.succ_frame, ReferenceFrame::WorldAligned);
    const SE3 Tp = framePlacement(model_, w.data, c.pred_frame);
    const SE3 Ts = framePlacement(model_, w.data, c.succ_frame);
    const SE3 Tc = Ts * c.succ_T_cut;
    const Vector3 rho = Tc.p - Ts.p;
    const Vector3 r = Tc.p - Tp.p;
    const Vector3 vc = vs.v + vs.w.cross(rho);
    const Vector3 acc_c = as.v + as.w.cross(rho) + vs.w.cross(vs.w.cross(rho));
    const Vector3 rd = vc - vp.v;
    const Vector3 x = rd - vp.w.cross(r);
    const Vector3 p_dd = Tp.R.transpose() * (acc_c - ap.v - ap.w.cross(r) - vp.w.cross(rd) - vp.w.cross(x));
    const Vector3 w_rel = Tp.R.transpose() * (vs.w - vp.w);
    const Vector3 w_dd = Tp.R.transpose() * (as.w - ap.w - vp.w.cross(vs.w - vp.w));
    const Matrix3 R_rel = Tp.R.transpose() * Tc.R;
    const int na = static_cast<int>(c.a.size());
    for (int j = 0; j < na; ++j) {
      if (c.rotational[j]) {
        // φ̈ of aᵀ R b with d/dt (R b) = ω × R b.
        const Vector3 Rb = R_rel * c.b[j];
        w.k[row + j] = -(w_dd.dot(Rb.cross(c.a[j])) + w_rel.dot(w_rel.cross(Rb).cross(c.a[j])));
      } else {
        w.k[row + j] = -c.a[j].dot(p_dd);
      }
    }
    row += na;
  }
}

void NumericalModule::constraints(ConstVectorRef q, ConstVectorRef qd, ModuleState& s, Eigen::Ref<VectorX> phi,
                                  Eigen::Ref<MatrixX> K, Eigen::Ref<VectorX> k) const {
  auto& w = dynamic_cast<Work&>(*s.work);  // throws std::bad_cast for another module's state
  w.q = q;
  evaluate(w, w.q, true);
  w.qd = qd;
  constraintBias(w);
  phi = w.phi;
  K = w.K;
  k = w.k;
}

void NumericalModule::closure(ConstVectorRef y, ConstVectorRef yd, ModuleState& s) const {
  auto& w = dynamic_cast<Work&>(*s.work);  // throws std::bad_cast for another module's state
  // Works on w.q only, so s stays untouched if the solve fails.
  solveAlongPath(w, s.q, indep_idx_, s.y, y, dep_idx_, "positions from independent joints");
  // The last Newton evaluation holds K at the solution; its dependent columns are in w.dep.A.
  LeastSquares& ls = w.dep;
  const int nd = static_cast<int>(dep_idx_.size());
  for (int j = 0; j < nd; ++j) ls.A.col(j) = w.K.col(dep_idx_[j]);
  if (!ls.factor()) {
    throw NumericalError(source_, "module '" + spec().label() + "'",
                         "singular constraint Jacobian K_d at the solution");
  }
  for (int j = 0; j < m(); ++j) w.Ki.col(j) = w.K.col(indep_idx_[j]);
  ls.solve(w.Ki, w.Gd);
  s.G.setZero();
  for (int j = 0; j < m(); ++j) s.G(indep_idx_[j], j) = 1.0;
  for (int i = 0; i < nd; ++i) s.G.row(dep_idx_[i]) = -w.Gd.row(i);

  // Bias: K q̈ = k with k = −K̇ q̇, from the constraint accelerations at q̈ = 0.
  w.qd.noalias() = s.G * yd;
  constraintBias(w);
  ls.solve(w.k, w.gd);
  s.g.setZero();
  for (int i = 0; i < nd; ++i) s.g[dep_idx_[i]] = w.gd[i];
  s.q = w.q;
  s.y = y;
  updateActuatorJacobian(s);
}

void NumericalModule::independentFromActuated(ConstVectorRef u, ModuleState& s) const {
  auto& w = dynamic_cast<Work&>(*s.work);  // throws std::bad_cast for another module's state
  for (int r = 0; r < p(); ++r) w.u_prev[r] = s.q[activeIndex()[r]];
  solveAlongPath(w, s.q, activeIndex(), w.u_prev, u, nonactive_idx_, "positions from actuated joints");
  for (int j = 0; j < m(); ++j) s.y[j] = w.q[indep_idx_[j]];
  s.q = w.q;
  s.yd.setZero();
  closure(s.y, s.yd, s);
}

}  // namespace spindle
