#include "spindle/hybrid/constraint_embedding.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "../algorithms/joint_calc.hpp"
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

std::string moduleWho(const HybridModel& hm, int module) {
  return "module '" + hm.modules[module]->spec().label() + "'";
}

[[noreturn]] void throwSingular(const HybridModel& hm, const EmbeddingNode& node, double pivot) {
  std::string who = moduleWho(hm, node.module);
  if (!node.embedded) who += ": joint '" + hm.tree.joint_name[node.first_body] + "'";
  throw NumericalError(
      hm.submechanism_file, who,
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

void closeLoops(const HybridModel& hm, HybridData& hd, ConstVectorRef y, ConstVectorRef yd) {
  if (y.size() != hm.nqy || yd.size() != hm.m)
    throw Error(hm.submechanism_file, "y/ẏ",
                "expected " + std::to_string(hm.nqy) + " positions and " + std::to_string(hm.m) + " velocities");
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    ModuleState& s = hd.modules[i];
    mod.closure(y.segment(hm.y_offset[i], mod.nqy()), yd.segment(hm.yd_offset[i], mod.m()), s);
    hd.q.segment(hm.q_offset[i], mod.nq()) = s.q;
    hd.qd.segment(hm.v_offset[i], mod.n()).noalias() = s.G * yd.segment(hm.yd_offset[i], mod.m());
  }
  hd.y = y;
  hd.yd = yd;
}

// First pass: poses, velocities, velocity products and rigid-body bias forces of every body; for
// the bodies of embedded nodes also ᵖT_b, J_b and c'_b, recursively from the handle.
void firstPass(const HybridModel& hm, HybridData& hd, bool dynamic, const ExternalForces* f_ext) {
  const Model& t = hm.tree;
  Data& d = hd.tree;
  EmbeddingWorkspace& ws = hd.embedding;
  for (int i = 1; i < t.nbodies; ++i) {
    detail::jointPlacement(t, d, i, hd.q);
    d.IA[i] = t.inertia[i].matrix();
    if (dynamic) {
      const Motion vj = detail::jointVelocity(t, d, i, hd.qd);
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
    const ModuleState& s = hd.modules[node.module];
    const int v0 = hm.v_offset[node.module];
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

// Second pass, inertia part (depends on q only): articulated inertias, the serial joints' U and
// D⁻¹, the embedded nodes' L and K.
void inertiaPass(const HybridModel& hm, HybridData& hd) {
  const Model& t = hm.tree;
  Data& d = hd.tree;
  EmbeddingWorkspace& ws = hd.embedding;
  for (int n = static_cast<int>(ws.nodes.size()) - 1; n >= 0; --n) {
    const EmbeddingNode& node = ws.nodes[n];
    const int p = node.handle;
    if (!node.embedded) {
      const int i = node.first_body;
      const int iv = t.idx_v[i];
      const Matrix6& IA = d.IA[i];
      if (t.joint_type[i] == JointType::Floating) {  // IA is kept: the later passes need it
        Matrix6 D = IA;
        D.diagonal() += t.armature.segment<6>(iv);
        Eigen::LLT<Matrix6> llt(D);
        if (llt.info() != Eigen::Success) throwSingular(hm, node, D.determinant());
        d.Dinv_ff[i] = llt.solve(Matrix6::Identity());
        if (p > 0) {
          const Matrix6 Ia = IA - IA * d.Dinv_ff[i] * IA;
          detail::addTransformedInertia(d.X_parent[i], Ia, d.IA[p]);
        }
        continue;
      }
      const Vector6 U = IA * d.S[i].toVector();
      const double D = U.dot(d.S[i].toVector()) + t.armature[iv];
      if (!(D > 0.0)) throwSingular(hm, node, D);
      d.U.col(iv) = U;
      d.D_inv[iv] = 1.0 / D;
      if (p > 0) {
        Matrix6& Ia = d.IA[i];  // becomes the reduced inertia: the bias pass needs Ia, not IA
        Ia.noalias() -= (d.D_inv[iv] * U) * U.transpose();
        detail::addTransformedInertia(d.X_parent[i], Ia, d.IA[p]);
      }
      continue;
    }
    const ModuleState& s = hd.modules[node.module];
    const int v0 = hm.v_offset[node.module];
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
    for (int k = 0; k < hm.modules[node.module]->n(); ++k) {
      const double arm = t.armature[v0 + k];
      if (arm == 0.0) continue;
      for (int j = 0; j < node.m; ++j)
        for (int i = 0; i <= j; ++i) Lf(j, i) += arm * s.G(k, j) * s.G(k, i);
    }
    const double pivot = choleskyInPlace(Lf);
    if (pivot != 1.0) throwSingular(hm, node, pivot);
    for (int j = 0; j < node.m; ++j) {  // K = L⁻¹ U_Aᵀ by forward substitution
      Vector6 kj = UA.col(j);
      for (int i = 0; i < j; ++i) kj -= Lf(j, i) * K.row(i).transpose();
      kj /= Lf(j, j);
      K.row(j) = kj.transpose();
      if (p > 0) I_sum.noalias() -= kj * kj.transpose();
    }
    if (p > 0) d.IA[p] += I_sum;
  }
}

// Second pass, bias part: articulated bias forces for the applied independent forces ws.tau_y.
void biasPass(const HybridModel& hm, HybridData& hd) {
  const Model& t = hm.tree;
  Data& d = hd.tree;
  EmbeddingWorkspace& ws = hd.embedding;
  for (int n = static_cast<int>(ws.nodes.size()) - 1; n >= 0; --n) {
    const EmbeddingNode& node = ws.nodes[n];
    const int p = node.handle;
    if (!node.embedded) {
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
        continue;
      }
      const double u = ws.tau_y[node.yd] - d.pA[i].dot(d.S[i].toVector());
      d.u[iv] = u;
      if (p > 0) {
        Vector6 pa = d.pA[i] + d.U.col(iv) * (d.D_inv[iv] * u);
        pa.noalias() += d.IA[i] * d.c[i].toVector();
        d.pA[p] += d.X_parent[i].act(Force(pa)).toVector();
      }
      continue;
    }
    const ModuleState& s = hd.modules[node.module];
    const int v0 = hm.v_offset[node.module];
    auto z = ws.z.segment(node.yd, node.m);
    z = ws.tau_y.segment(node.yd, node.m);
    Vector6 p_sum = Vector6::Zero();
    for (int b = node.first_body; b < node.first_body + node.bodies; ++b) {
      Vector6 beta = d.pA[b];
      beta.noalias() += d.IA[b] * ws.c[b].toVector();
      for (int j = 0; j < node.m; ++j) z[j] -= ws.J.col(ws.body_col[b] + j).dot(beta);
      if (p > 0) p_sum += ws.T[b].act(Force(beta)).toVector();
    }
    for (int k = 0; k < hm.modules[node.module]->n(); ++k) {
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
}

// Third pass: ÿ node by node into hd.ydd, q̈ into hd.qdd, body accelerations into data.a_g.
void accelerationPass(const HybridModel& hm, HybridData& hd, bool gravity) {
  const Model& t = hm.tree;
  Data& d = hd.tree;
  EmbeddingWorkspace& ws = hd.embedding;
  d.a_g[0] = gravity ? Motion(Vector3::Zero(), -t.gravity) : Motion::Zero();
  for (const EmbeddingNode& node : ws.nodes) {
    const int p = node.handle;
    if (!node.embedded) {
      const int i = node.first_body;
      const int iv = t.idx_v[i];
      const Vector6 a_pre = (d.X_parent[i].actInv(d.a_g[p]) + d.c[i]).toVector();
      if (t.joint_type[i] == JointType::Floating) {
        const Vector6 dd = d.Dinv_ff[i] * (d.u.segment<6>(iv) - d.IA[i] * a_pre);
        hd.ydd.segment<6>(node.yd) = dd;
        hd.qdd.segment<6>(iv) = dd;
        d.a_g[i] = Motion(Vector6(a_pre + dd));
        continue;
      }
      const double dd = d.D_inv[iv] * (d.u[iv] - d.U.col(iv).dot(a_pre));
      hd.ydd[node.yd] = dd;
      hd.qdd[iv] = dd;
      d.a_g[i] = Motion(a_pre) + d.S[i] * dd;
      continue;
    }
    const ModuleState& s = hd.modules[node.module];
    const int v0 = hm.v_offset[node.module];
    auto ydd = hd.ydd.segment(node.yd, node.m);
    const MatrixX& Lf = ws.L[node.factor];
    const MatrixX& K = ws.K[node.factor];
    const Vector6 a_p = d.a_g[p].toVector();
    for (int j = 0; j < node.m; ++j) ydd[j] = ws.z[node.yd + j] - a_p.dot(K.row(j).transpose());
    for (int j = node.m - 1; j >= 0; --j) {  // ÿ = L⁻ᵀ (z − K a_p)
      for (int i = j + 1; i < node.m; ++i) ydd[j] -= Lf(i, j) * ydd[i];
      ydd[j] /= Lf(j, j);
    }
    auto qdd = hd.qdd.segment(v0, hm.modules[node.module]->n());
    qdd = s.g;
    qdd.noalias() += s.G * ydd;
    for (int b = node.first_body; b < node.first_body + node.bodies; ++b)
      d.a_g[b] = d.X_parent[b].actInv(d.a_g[t.parent[b]]) + d.c[b] + d.S[b] * qdd[t.idx_v[b] - v0];
  }
}

void requireSupported(const HybridModel& hm, const HybridData& hd) {
  if (!hd.embedding.unsupported.empty())
    throw ModelError(hm.submechanism_file, "constraint embedding", hd.embedding.unsupported);
}

// u, u̇, ü = Q (q, q̇, q̈) once ÿ and q̈ are known (as systemState does).
void actuatorStates(const HybridModel& hm, HybridData& hd) {
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    const ModuleState& s = hd.modules[i];
    for (int r = 0; r < mod.p(); ++r) {
      const int a = mod.activeIndex()[r];
      hd.u[hm.u_offset[i] + r] = s.q[a];
      hd.ud[hm.u_offset[i] + r] = hd.qd[hm.v_offset[i] + a];
      hd.udd[hm.u_offset[i] + r] = hd.qdd[hm.v_offset[i] + a];
    }
  }
}

// Everything after hd.embedding.tau_y holds the applied independent forces.
void solveEmbedding(const HybridModel& hm, HybridData& hd, const ExternalForces* f_ext) {
  firstPass(hm, hd, true, f_ext);
  inertiaPass(hm, hd);
  biasPass(hm, hd);
  accelerationPass(hm, hd, true);
  actuatorStates(hm, hd);
}

// H_y⁻¹ applied to hd.embedding.tau_y into hd.ydd, after closeLoops at ẏ = 0: the same passes
// without velocity, gravity or external forces solve H_y ÿ = τ_y (eq. 8.26 in recursive form).
void applyInverse(const HybridModel& hm, HybridData& hd) {
  firstPass(hm, hd, false, nullptr);
  inertiaPass(hm, hd);
  biasPass(hm, hd);
  accelerationPass(hm, hd, false);
}

}  // namespace

void forwardDynamicsEmbedding(const HybridModel& hm, HybridData& hd, ConstVectorRef y, ConstVectorRef yd,
                              ConstVectorRef tau_u, const ExternalForces* f_ext) {
  if (tau_u.size() != hm.p)
    throw Error(hm.submechanism_file, "τ_u", "expected " + std::to_string(hm.p) + " actuator forces");
  requireSupported(hm, hd);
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
  hd.embedding.tau_y = hd.tau_y;
  solveEmbedding(hm, hd, f_ext);
}

void forwardDynamicsEmbeddingIndependent(const HybridModel& hm, HybridData& hd, ConstVectorRef y, ConstVectorRef yd,
                                         ConstVectorRef tau_y, const ExternalForces* f_ext) {
  if (tau_y.size() != hm.m) throw Error(hm.submechanism_file, "τ_y", "expected " + std::to_string(hm.m) + " forces");
  requireSupported(hm, hd);
  hd.tau_y = tau_y;
  hd.embedding.tau_y = tau_y;
  closeLoops(hm, hd, y, yd);
  solveEmbedding(hm, hd, f_ext);
}

void applyInverseIndependentMassMatrix(const HybridModel& hm, HybridData& hd, ConstVectorRef y, ConstVectorRef v,
                                       Eigen::Ref<VectorX> out) {
  if (v.size() != hm.m || out.size() != hm.m)
    throw Error(hm.submechanism_file, "H_y⁻¹ v", "expected vectors of " + std::to_string(hm.m) + " entries");
  requireSupported(hm, hd);
  hd.embedding.tau_y = v;  // before closing: out may alias hd.y / hd.yd
  closeLoops(hm, hd, y, hd.embedding.yd_zero);
  applyInverse(hm, hd);
  out = hd.ydd;
}

void applyInverseActuationMassMatrix(const HybridModel& hm, HybridData& hd, ConstVectorRef y, ConstVectorRef v,
                                     Eigen::Ref<VectorX> out) {
  if (v.size() != hm.m || out.size() != hm.m)
    throw Error(hm.submechanism_file, "H_u⁻¹ v", "expected vectors of " + std::to_string(hm.m) + " entries");
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    if (mod.p() != 0 && mod.p() != mod.m())
      throw ModelError(hm.submechanism_file, moduleWho(hm, i),
                       "the actuation-space inertia needs a square G_u (redundant actuation has no unique one)");
  }
  // H_u⁻¹ = T⁻¹ H_y⁻¹ T⁻ᵀ with T⁻¹ = blockdiag(1, G_u,i): the closure must come first for G_u.
  requireSupported(hm, hd);
  EmbeddingWorkspace& ws = hd.embedding;
  closeLoops(hm, hd, y, ws.yd_zero);
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    const auto vi = v.segment(hm.yd_offset[i], mod.m());
    auto ti = ws.w.segment(hm.yd_offset[i], mod.m());
    if (mod.p() == 0) {
      ti = vi;
    } else {
      ti.noalias() = hd.modules[i].Gu.transpose() * vi;
    }
  }
  ws.tau_y = ws.w;
  applyInverse(hm, hd);
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    const auto zi = hd.ydd.segment(hm.yd_offset[i], mod.m());
    auto oi = out.segment(hm.yd_offset[i], mod.m());
    if (mod.p() == 0) {
      oi = zi;
    } else {
      oi.noalias() = hd.modules[i].Gu * zi;
    }
  }
}

}  // namespace spindle
