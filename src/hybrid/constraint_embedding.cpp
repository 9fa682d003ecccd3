#include "spindle/hybrid/constraint_embedding.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "../algorithms/joint_calc.hpp"
#include "close_loops.hpp"
#include "small_products.hpp"
#include "spindle/error.hpp"

// Constraint-embedding forward dynamics (book §8.4). A parallel module is one node whose bodies
// move as a_b = ᵇX_p a_p + J_b ÿ + c'_b: every body's acceleration is fixed by its handle p's and the
// module's ÿ. The book stacks the bodies into 6n-vectors (I_G, A(p,G), J_G); here the stacked
// products are sums over the node's bodies, so nothing 6n×6n is formed:
//   D   = Σ J_bᵀ I_bᴬ J_b + Gᵀ diag(armature) G        (m×m)
//   U_A = Σ ᵇX_pᵀ I_bᴬ J_b = A(p,G)ᵀ U_G                (6×m)
//   u   = τ_y − Σ J_bᵀ β_b − Gᵀ diag(armature) g,  β_b = p_bᴬ + I_bᴬ c'_b
// and the node hands I_pᴬ += Σ ᵇX_pᵀ I_bᴬ ᵇX_p − U_A D⁻¹ U_Aᵀ, p_pᴬ += Σ ᵇX_pᵀ β_b + U_A D⁻¹ u to
// its handle; I_bᴬ already holds the children hanging off body b (the book's A(G,c)ᵀ I_cᴬ A(G,c)).
// The third pass is ÿ = D⁻¹ (u − U_Aᵀ a_p), q̈ = G ÿ + g. With D = L Lᵀ, K = L⁻¹ U_Aᵀ, z = L⁻¹ u:
// U_A D⁻¹ U_Aᵀ = KᵀK and ÿ = L⁻ᵀ (z − K a_p). Serial modules are ordinary ABA steps.

namespace spindle {

namespace {

std::string moduleWho(const HybridModel& model, int module) {
  return "module '" + model.modules[module]->spec().label() + "'";
}

[[noreturn]] void throwSingular(const HybridModel& model, const EmbeddingNode& node, double pivot) {
  std::string who = moduleWho(model, node.module);
  if (!node.embedded) who += ": joint '" + model.tree.joint_name[node.first_body] + "'";
  throw NumericalError(
      model.submechanism_file, who,
      "articulated inertia of the node is singular (pivot " + std::to_string(pivot) +
          "; massless or inertia-free subtree): forward dynamics by constraint embedding is undefined");
}

// In-place lower Cholesky factor of the small SPD matrix D; returns the failing pivot, or 1 on
// success. Hand-written so that a singular node is reported with its module (and nothing allocates).
double choleskyInPlace(MatrixX& D) {
  const int m = static_cast<int>(D.rows());
  double scale = 0.0;
  for (int j = 0; j < m; ++j) scale = std::max(scale, std::abs(D(j, j)));
  for (int j = 0; j < m; ++j) {
    double d = D(j, j);
    for (int k = 0; k < j; ++k) d -= D(j, k) * D(j, k);
    if (!(d > 1e-14 * scale)) return d;
    const double l = std::sqrt(d);
    D(j, j) = l;
    for (int i = j + 1; i < m; ++i) {
      double s = D(i, j);
      for (int k = 0; k < j; ++k) s -= D(i, k) * D(j, k);
      D(i, j) = s / l;
    }
    for (int i = 0; i < j; ++i) D(i, j) = 0.0;
  }
  return 1.0;
}

// The loop closure, then q̇ = G ẏ for the embedding's velocity pass.
void closeLoops(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd) {
  detail::closeLoops(model, data, y, yd);
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    detail::multiplySmall(data.modules[i].G, yd.segment(model.yd_offset[i], mod.m()),
                          data.qd.segment(model.v_offset[i], mod.n()));
  }
}

// First pass: poses, velocities, velocity products and rigid-body bias forces of every body; for
// the bodies of embedded nodes also ᵖT_b, J_b and c'_b, recursively from the handle.
void firstPass(const HybridModel& model, HybridData& data, bool dynamic, const ExternalForces* f_ext) {
  const Model& t = model.tree;
  Data& d = data.tree;
  EmbeddingWorkspace& ws = data.embedding;
  detail::revoluteSinCos(t, d, data.q);
  for (int i = 1; i < t.nbodies; ++i) {
    detail::jointPlacement(t, d, i, data.q);
    d.IA[i] = t.inertia[i].matrix();
    if (dynamic) {
      const Motion vj = detail::jointVelocity(t, d, i, data.qd);
      d.v[i] = d.X_parent[i].actInv(d.v[t.parent[i]]) + vj;
      d.c[i] = d.v[i].cross(vj);
      Force pA = crossDual(d.v[i], t.inertia[i] * d.v[i]);
      if (f_ext) pA -= (*f_ext)[i];
      d.pA[i] = pA.toVector();
    } else {
      d.v[i] = Motion::Zero();
      d.c[i] = Motion::Zero();
      d.pA[i].setZero();
    }
  }
  for (const EmbeddingNode& node : ws.nodes) {
    if (!node.embedded) continue;
    const ModuleState& s = data.modules[node.module];
    const int v0 = model.v_offset[node.module];
    for (int b = node.first_body; b < node.first_body + node.bodies; ++b) {
      const int lam = t.parent[b];
      const int k = t.idx_v[b] - v0;
      const SE3& X = d.X_parent[b];
      const Motion& S = d.S[b];
      auto Jb = ws.J.middleCols(ws.body_col[b], node.m);
      Motion cb = d.c[b] + S * s.g[k];
      if (lam == node.handle) {
        ws.T[b] = X;
        for (int j = 0; j < node.m; ++j) Jb.col(j) = (S * s.G(k, j)).toVector();
      } else {
        ws.T[b] = ws.T[lam] * X;
        const auto Jl = ws.J.middleCols(ws.body_col[lam], node.m);
        for (int j = 0; j < node.m; ++j) {
          const Motion from_parent = X.actInv(Motion(Vector3(Jl.col(j).head<3>()), Vector3(Jl.col(j).tail<3>())));
          Jb.col(j) = (from_parent + S * s.G(k, j)).toVector();
        }
        cb += X.actInv(ws.c[lam]);
      }
      ws.c[b] = cb;
    }
  }
}

// Second pass, inertia part, of a serial node (one tree joint): an ordinary ABA step. A floating
// joint keeps IA (the later passes need it) and stores its 6×6 D⁻¹; a 1-DoF joint leaves the
// reduced inertia Ia in d.IA[i] (the bias pass needs Ia, not IA).
void inertiaSerial(const HybridModel& model, HybridData& data, const EmbeddingNode& node) {
  const Model& t = model.tree;
  Data& d = data.tree;
  const int p = node.handle;
  const int i = node.first_body;
  const int iv = t.idx_v[i];
  const Matrix6& IA = d.IA[i];
  if (t.joint_type[i] == JointType::Floating) {
    Matrix6 D = IA;
    D.diagonal() += t.armature.segment<6>(iv);
    Eigen::LLT<Matrix6> llt(D);
    if (llt.info() != Eigen::Success) throwSingular(model, node, D.determinant());
    d.Dinv_ff[i] = llt.solve(Matrix6::Identity());
    if (p > 0) {
      const Matrix6 Ia = IA - IA * d.Dinv_ff[i] * IA;
      detail::addTransformedInertia(d.X_parent[i], Ia, d.IA[p]);
    }
    return;
  }
  const Vector6 U = IA * d.S[i].toVector();
  const double D = U.dot(d.S[i].toVector()) + t.armature[iv];
  if (!(D > 0.0)) throwSingular(model, node, D);
  d.U.col(iv) = U;
  d.D_inv[iv] = 1.0 / D;
  if (p > 0) {
    Matrix6& Ia = d.IA[i];
    Ia.noalias() -= (d.D_inv[iv] * U) * U.transpose();
    detail::addTransformedInertia(d.X_parent[i], Ia, d.IA[p]);
  }
}

// Lower triangle of D += Gᵀ diag(armature) G for the joints of an embedded node.
void addArmature(const HybridModel& model, const EmbeddingNode& node, const ModuleState& s, MatrixX& Lf) {
  const int v0 = model.v_offset[node.module];
  for (int k = 0; k < model.modules[node.module]->n(); ++k) {
    const double arm = model.tree.armature[v0 + k];
    if (arm == 0.0) continue;
    for (int j = 0; j < node.m; ++j) {
      for (int i = 0; i <= j; ++i) Lf(j, i) += arm * s.G(k, j) * s.G(k, i);
    }
  }
}

// Second pass, inertia part, of an embedded node: its L and K, and I_pᴬ of its handle.
void inertiaEmbedded(const HybridModel& model, HybridData& data, const EmbeddingNode& node) {
  Data& d = data.tree;
  EmbeddingWorkspace& ws = data.embedding;
  const int p = node.handle;
  MatrixX& Lf = ws.L[node.factor];
  MatrixX& K = ws.K[node.factor];
  auto UA = ws.UA.leftCols(node.m);
  Lf.setZero();
  UA.setZero();
  Matrix6 I_sum = Matrix6::Zero();
  // Column by column with fixed-size 6-vectors: m is small, and dynamic-size products cost more
  // in dispatch than in flops here. Only D's lower triangle is formed (choleskyInPlace reads it).
  for (int b = node.first_body; b < node.first_body + node.bodies; ++b) {
    const int col = ws.body_col[b];
    const SE3& T = ws.T[b];
    for (int j = 0; j < node.m; ++j) {
      const Vector6 f = d.IA[b] * ws.J.col(col + j);
      ws.F.col(col + j) = f;
      UA.col(j) += T.act(Force(f)).toVector();
      for (int i = 0; i <= j; ++i) Lf(j, i) += ws.J.col(col + i).dot(f);
    }
    if (p > 0) detail::addTransformedInertia(T, d.IA[b], I_sum);
  }
  addArmature(model, node, data.modules[node.module], Lf);
  const double pivot = choleskyInPlace(Lf);
  if (pivot != 1.0) throwSingular(model, node, pivot);
  for (int j = 0; j < node.m; ++j) {  // K = L⁻¹ U_Aᵀ by forward substitution
    Vector6 kj = UA.col(j);
    for (int i = 0; i < j; ++i) kj -= Lf(j, i) * K.row(i).transpose();
    kj /= Lf(j, j);
    K.row(j) = kj.transpose();
    if (p > 0) I_sum.noalias() -= kj * kj.transpose();
  }
  if (p > 0) d.IA[p] += I_sum;
}

// Second pass, inertia part (depends on q only): articulated inertias, the serial joints' U and
// D⁻¹, the embedded nodes' L and K.
void inertiaPass(const HybridModel& model, HybridData& data) {
  const EmbeddingWorkspace& ws = data.embedding;
  for (int n = static_cast<int>(ws.nodes.size()) - 1; n >= 0; --n) {
    const EmbeddingNode& node = ws.nodes[n];
    if (node.embedded) {
      inertiaEmbedded(model, data, node);
    } else {
      inertiaSerial(model, data, node);
    }
  }
}

// Second pass, bias part, of a serial node: its u (d.u) and p_pᴬ of its handle.
void biasSerial(const HybridModel& model, HybridData& data, const EmbeddingNode& node) {
  const Model& t = model.tree;
  Data& d = data.tree;
  const EmbeddingWorkspace& ws = data.embedding;
  const int p = node.handle;
  const int i = node.first_body;
  const int iv = t.idx_v[i];
  if (t.joint_type[i] == JointType::Floating) {
    d.u.segment<6>(iv) = ws.tau_y.segment<6>(node.yd) - d.pA[i];
    if (p > 0) {
      const Matrix6& IA = d.IA[i];
      const Vector6 c = d.c[i].toVector();
      const Vector6 Ic = IA * c;
      const Vector6 pa = d.pA[i] + Ic - IA * (d.Dinv_ff[i] * Ic) + IA * (d.Dinv_ff[i] * d.u.segment<6>(iv));
      d.pA[p] += d.X_parent[i].act(Force(pa)).toVector();
    }
    return;
  }
  const double u = ws.tau_y[node.yd] - d.pA[i].dot(d.S[i].toVector());
  d.u[iv] = u;
  if (p > 0) {
    Vector6 pa = d.pA[i] + d.U.col(iv) * (d.D_inv[iv] * u);
    pa.noalias() += d.IA[i] * d.c[i].toVector();
    d.pA[p] += d.X_parent[i].act(Force(pa)).toVector();
  }
}

// Second pass, bias part, of an embedded node: z = L⁻¹ u (into ws.z) and p_pᴬ of its handle.
void biasEmbedded(const HybridModel& model, HybridData& data, const EmbeddingNode& node) {
  const Model& t = model.tree;
  Data& d = data.tree;
  EmbeddingWorkspace& ws = data.embedding;
  const int p = node.handle;
  const ModuleState& s = data.modules[node.module];
  const int v0 = model.v_offset[node.module];
  auto z = ws.z.segment(node.yd, node.m);
  z = ws.tau_y.segment(node.yd, node.m);
  Vector6 p_sum = Vector6::Zero();
  for (int b = node.first_body; b < node.first_body + node.bodies; ++b) {
    Vector6 beta = d.pA[b];
    beta.noalias() += d.IA[b] * ws.c[b].toVector();
    for (int j = 0; j < node.m; ++j) z[j] -= ws.J.col(ws.body_col[b] + j).dot(beta);
    if (p > 0) p_sum += ws.T[b].act(Force(beta)).toVector();
  }
  for (int k = 0; k < model.modules[node.module]->n(); ++k) {
    const double arm = t.armature[v0 + k];
    if (arm == 0.0) continue;
    for (int j = 0; j < node.m; ++j) z[j] -= arm * s.g[k] * s.G(k, j);
  }
  const MatrixX& Lf = ws.L[node.factor];
  const MatrixX& K = ws.K[node.factor];
  for (int j = 0; j < node.m; ++j) {  // z = L⁻¹ u
    for (int i = 0; i < j; ++i) z[j] -= Lf(j, i) * z[i];
    z[j] /= Lf(j, j);
    if (p > 0) p_sum += K.row(j).transpose() * z[j];
  }
  if (p > 0) d.pA[p] += p_sum;
}

// Second pass, bias part: articulated bias forces for the applied independent forces ws.tau_y.
void biasPass(const HybridModel& model, HybridData& data) {
  const EmbeddingWorkspace& ws = data.embedding;
  for (int n = static_cast<int>(ws.nodes.size()) - 1; n >= 0; --n) {
    const EmbeddingNode& node = ws.nodes[n];
    if (node.embedded) {
      biasEmbedded(model, data, node);
    } else {
      biasSerial(model, data, node);
    }
  }
}

// Third pass: ÿ node by node into data.ydd, q̈ into data.qdd, body accelerations into data.tree.a_g.
void accelerationPass(const HybridModel& model, HybridData& data, bool gravity) {
  const Model& t = model.tree;
  Data& d = data.tree;
  EmbeddingWorkspace& ws = data.embedding;
  d.a_g[0] = gravity ? Motion(Vector3::Zero(), -t.gravity) : Motion::Zero();
  for (const EmbeddingNode& node : ws.nodes) {
    const int p = node.handle;
    if (!node.embedded) {
      const int i = node.first_body;
      const int iv = t.idx_v[i];
      const Vector6 a_pre = (d.X_parent[i].actInv(d.a_g[p]) + d.c[i]).toVector();
      if (t.joint_type[i] == JointType::Floating) {
        const Vector6 dd = d.Dinv_ff[i] * (d.u.segment<6>(iv) - d.IA[i] * a_pre);
        data.ydd.segment<6>(node.yd) = dd;
        data.qdd.segment<6>(iv) = dd;
        d.a_g[i] = Motion(Vector6(a_pre + dd));
        continue;
      }
      const double dd = d.D_inv[iv] * (d.u[iv] - d.U.col(iv).dot(a_pre));
      data.ydd[node.yd] = dd;
      data.qdd[iv] = dd;
      d.a_g[i] = Motion(a_pre) + d.S[i] * dd;
      continue;
    }
    const ModuleState& s = data.modules[node.module];
    const int v0 = model.v_offset[node.module];
    auto ydd = data.ydd.segment(node.yd, node.m);
    const MatrixX& Lf = ws.L[node.factor];
    const MatrixX& K = ws.K[node.factor];
    const Vector6 a_p = d.a_g[p].toVector();
    for (int j = 0; j < node.m; ++j) ydd[j] = ws.z[node.yd + j] - a_p.dot(K.row(j).transpose());
    for (int j = node.m - 1; j >= 0; --j) {  // ÿ = L⁻ᵀ (z − K a_p)
      for (int i = j + 1; i < node.m; ++i) ydd[j] -= Lf(i, j) * ydd[i];
      ydd[j] /= Lf(j, j);
    }
    auto qdd = data.qdd.segment(v0, model.modules[node.module]->n());
    qdd = s.g;
    qdd.noalias() += s.G * ydd;
    for (int b = node.first_body; b < node.first_body + node.bodies; ++b) {
      d.a_g[b] = d.X_parent[b].actInv(d.a_g[t.parent[b]]) + d.c[b] + d.S[b] * qdd[t.idx_v[b] - v0];
    }
  }
}

void requireSupported(const HybridModel& model, const HybridData& data) {
  if (!data.embedding.unsupported.empty()) {
    throw ModelError(model.submechanism_file, "constraint embedding", data.embedding.unsupported);
  }
}

// u, u̇, ü = Q (q, q̇, q̈) once ÿ and q̈ are known (as systemState does).
void actuatorStates(const HybridModel& model, HybridData& data) {
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    const ModuleState& s = data.modules[i];
    for (int r = 0; r < mod.p(); ++r) {
      const int a = mod.activeIndex()[r];
      data.u[model.u_offset[i] + r] = s.q[a];
      data.ud[model.u_offset[i] + r] = data.qd[model.v_offset[i] + a];
      data.udd[model.u_offset[i] + r] = data.qdd[model.v_offset[i] + a];
    }
  }
}

// Everything after data.embedding.tau_y holds the applied independent forces.
void solveEmbedding(const HybridModel& model, HybridData& data, const ExternalForces* f_ext) {
  firstPass(model, data, true, f_ext);
  inertiaPass(model, data);
  biasPass(model, data);
  accelerationPass(model, data, true);
  actuatorStates(model, data);
}

// H_y⁻¹ applied to data.embedding.tau_y into data.ydd, after closeLoops at ẏ = 0: the same passes
// without velocity, gravity or external forces solve H_y ÿ = τ_y (eq. 8.26 in recursive form).
void applyInverse(const HybridModel& model, HybridData& data) {
  firstPass(model, data, false, nullptr);
  inertiaPass(model, data);
  biasPass(model, data);
  accelerationPass(model, data, false);
}

}  // namespace

void forwardDynamicsEmbedding(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef yd,
                              ConstVectorRef tau_u, const ExternalForces* f_ext) {
  if (tau_u.size() != model.p) {
    throw Error(model.submechanism_file, "τ_u", "expected " + std::to_string(model.p) + " actuator forces");
  }
  requireSupported(model, data);
  closeLoops(model, data, y, yd);
  // τ_y = G_uᵀ τ_u: the actuators' power equals the independent joints' power.
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    auto ty = data.tau_y.segment(model.yd_offset[i], mod.m());
    if (mod.p() == 0) {
      ty.setZero();
    } else {
      ty.noalias() = data.modules[i].Gu.transpose() * tau_u.segment(model.u_offset[i], mod.p());
    }
  }
  data.tau_u = tau_u;
  data.embedding.tau_y = data.tau_y;
  solveEmbedding(model, data, f_ext);
}

void forwardDynamicsEmbeddingIndependent(const HybridModel& model, HybridData& data, ConstVectorRef y,
                                         ConstVectorRef yd, ConstVectorRef tau_y, const ExternalForces* f_ext) {
  if (tau_y.size() != model.m) {
    throw Error(model.submechanism_file, "τ_y", "expected " + std::to_string(model.m) + " forces");
  }
  requireSupported(model, data);
  data.tau_y = tau_y;
  data.embedding.tau_y = tau_y;
  closeLoops(model, data, y, yd);
  solveEmbedding(model, data, f_ext);
}

void applyInverseIndependentMassMatrix(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef v,
                                       Eigen::Ref<VectorX> out) {
  if (v.size() != model.m || out.size() != model.m) {
    throw Error(model.submechanism_file, "H_y⁻¹ v", "expected vectors of " + std::to_string(model.m) + " entries");
  }
  requireSupported(model, data);
  data.embedding.tau_y = v;  // before closing: out may alias data.y / data.yd
  closeLoops(model, data, y, data.embedding.yd_zero);
  applyInverse(model, data);
  out = data.ydd;
}

void applyInverseActuationMassMatrix(const HybridModel& model, HybridData& data, ConstVectorRef y, ConstVectorRef v,
                                     Eigen::Ref<VectorX> out) {
  if (v.size() != model.m || out.size() != model.m) {
    throw Error(model.submechanism_file, "H_u⁻¹ v", "expected vectors of " + std::to_string(model.m) + " entries");
  }
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    if (mod.p() != 0 && mod.p() != mod.m()) {
      throw ModelError(model.submechanism_file, moduleWho(model, i),
                       "the actuation-space inertia needs a square G_u (redundant actuation has no unique one)");
    }
  }
  // H_u⁻¹ = T⁻¹ H_y⁻¹ T⁻ᵀ with T⁻¹ = blockdiag(1, G_u,i): the closure must come first for G_u.
  requireSupported(model, data);
  EmbeddingWorkspace& ws = data.embedding;
  closeLoops(model, data, y, ws.yd_zero);
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    const auto vi = v.segment(model.yd_offset[i], mod.m());
    auto ti = ws.w.segment(model.yd_offset[i], mod.m());
    if (mod.p() == 0) {
      ti = vi;
    } else {
      ti.noalias() = data.modules[i].Gu.transpose() * vi;
    }
  }
  ws.tau_y = ws.w;
  applyInverse(model, data);
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    const auto zi = data.ydd.segment(model.yd_offset[i], mod.m());
    auto oi = out.segment(model.yd_offset[i], mod.m());
    if (mod.p() == 0) {
      oi = zi;
    } else {
      oi.noalias() = data.modules[i].Gu * zi;
    }
  }
}

}  // namespace spindle
