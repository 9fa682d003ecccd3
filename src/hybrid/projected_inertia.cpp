#include "projected_inertia.hpp"

#include <cstddef>

#include "../algorithms/crba_steps.hpp"
#include "../algorithms/world_rnea.hpp"

namespace spindle::detail {

namespace {

/// Angular and linear halves as two chains: one chain of six multiply-adds is latency bound.
inline double dot6(const Vector6& a, const Vector6& b) {
  const double n = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double f = a[3] * b[3] + a[4] * b[4] + a[5] * b[5];
  return n + f;
}

/// F_a = I_c S_a for every coordinate, sweeping from the leaves so that each body's composite
/// inertia holds its whole subtree when its columns are taken (data.Ycrb starts as the bodies' own).
void compositeColumns(const Model& t, Data& td, ProjectedInertiaWorkspace& w) {
  for (int i = t.nbodies - 1; i >= 1; --i) {
    for (int a = t.idx_v[i]; a < t.idx_v[i] + t.joint_nv[i]; ++a) {
      Vector3 fn;
      Vector3 ff;
      compositeWrench(td.Ycrb[i], td.S_world[a], fn, ff);
      w.F[a] << fn, ff;
    }
    const int p = t.parent[i];
    if (p > 0) td.Ycrb[p] += td.Ycrb[i];
  }
}

/// diagonalBlock for one or two columns (lambdas, 2-DOF orientation modules), in registers: the
/// general loop's += on H_y makes every pair wait for the previous one's store.
void smallDiagonalBlock(const Model& t, const Data& td, const ProjectedInertiaWorkspace& w, int ci, int v0, int y0,
                        const MatrixX& G, MatrixX& Hy) {
  const bool two = G.cols() == 2;
  double h00 = 0.0;
  double h10 = 0.0;
  double h11 = 0.0;
  for (int k = w.pair_begin[ci]; k < w.pair_begin[ci + 1]; ++k) {
    const int r = w.pair_r[k];
    const int a = w.pair_a[k];
    double val = dot6(td.S_world[r], w.F[a]);
    const double ra0 = G(r - v0, 0);
    const double aa0 = G(a - v0, 0);
    const double ra1 = two ? G(r - v0, 1) : 0.0;
    const double aa1 = two ? G(a - v0, 1) : 0.0;
    if (r == a) {
      val += t.armature[a];
      h00 += aa0 * aa0 * val;
      h10 += aa1 * aa0 * val;
      h11 += aa1 * aa1 * val;
      continue;
    }
    // M(r, a) and M(a, r).
    h00 += 2.0 * ra0 * aa0 * val;
    h10 += (aa1 * ra0 + ra1 * aa0) * val;
    h11 += 2.0 * ra1 * aa1 * val;
  }
  Hy(y0, y0) = h00;
  if (two) {
    Hy(y0 + 1, y0) = h10;
    Hy(y0, y0 + 1) = h10;
    Hy(y0 + 1, y0 + 1) = h11;
  }
}

/// H_y(C, C) = M(C, C) of a serial module (G = I).
void serialDiagonalBlock(const Model& t, const Data& td, const ProjectedInertiaWorkspace& w, int ci, int v0, int y0,
                         MatrixX& Hy) {
  for (int k = w.pair_begin[ci]; k < w.pair_begin[ci + 1]; ++k) {
    const int r = w.pair_r[k];
    const int a = w.pair_a[k];
    double val = dot6(td.S_world[r], w.F[a]);
    if (r == a) val += t.armature[a];
    Hy(y0 + r - v0, y0 + a - v0) = val;
    Hy(y0 + a - v0, y0 + r - v0) = val;
  }
}

/// H_y(C, C) = Σ G(r, ·)ᵀ M(r, a) G(a, ·) over the module's pairs, M(r, a) = S_rᵀ F_a (with the
/// armature on the diagonal); H_y(C, C) = M(C, C) for a serial module (G = I).
void diagonalBlock(const Model& t, const Data& td, const ProjectedInertiaWorkspace& w, int ci, int v0, int y0,
                   const MatrixX& G, MatrixX& Hy) {
  const int m = static_cast<int>(G.cols());
  const int end = w.pair_begin[ci + 1];
  if (w.serial[ci] != 0) {
    serialDiagonalBlock(t, td, w, ci, v0, y0, Hy);
    return;
  }
  if (m == 0) return;  // a rigid module (every joint dependent) adds no rows to H_y
  if (m <= 2) {
    smallDiagonalBlock(t, td, w, ci, v0, y0, G, Hy);
    return;
  }
  for (int k = w.pair_begin[ci]; k < end; ++k) {
    const int r = w.pair_r[k];
    const int a = w.pair_a[k];
    const int lr = r - v0;
    const int la = a - v0;
    double val = dot6(td.S_world[r], w.F[a]);
    if (r == a) {
      val += t.armature[a];
      for (int c = 0; c < m; ++c) {
        const double gc = G(la, c) * val;
        for (int l = c; l < m; ++l) Hy(y0 + l, y0 + c) += G(la, l) * gc;
      }
      continue;
    }
    // M(r, a) and M(a, r): G(r, l) G(a, c) + G(a, l) G(r, c) into the lower triangle.
    for (int c = 0; c < m; ++c) {
      const double grc = G(lr, c) * val;
      const double gac = G(la, c) * val;
      for (int l = c; l < m; ++l) Hy(y0 + l, y0 + c) += G(la, l) * grc + G(lr, l) * gac;
    }
  }
  for (int c = 0; c < m; ++c) {
    for (int l = c + 1; l < m; ++l) Hy(y0 + c, y0 + l) = Hy(y0 + l, y0 + c);
  }
}

/// H_y(R, C) and H_y(C, R) for every module R on the root path of C (earlier in the tree, though
/// not necessarily in y): Σ G(a, k) F_a per exit and column, against the path's subspaces.
void couplingBlocks(const HybridModel& model, const HybridData& data, ProjectedInertiaWorkspace& w, int ci,
                    MatrixX& Hy) {
  const int v0 = model.v_offset[ci];
  const int y0 = model.yd_offset[ci];
  const int n = model.modules[ci]->n();
  const int m = model.modules[ci]->m();
  const MatrixX& G = data.modules[ci].G;
  const int slots = w.exit_begin[ci + 1] - w.exit_begin[ci];
  for (int s = 0; s < slots * m; ++s) w.F_exit[s].setZero();
  for (int a = v0; a < v0 + n; ++a) {
    const std::size_t fe = static_cast<std::size_t>(w.exit_slot_of_v[a]) * m;
    if (w.serial[ci] != 0) {
      w.F_exit[fe + a - v0] += w.F[a];
      continue;
    }
    for (int k = 0; k < m; ++k) w.F_exit[fe + k] += G(a - v0, k) * w.F[a];
  }
  for (int s = 0; s < slots; ++s) {
    const std::size_t fe = static_cast<std::size_t>(s) * m;
    const int e = w.exit_begin[ci] + s;
    for (int p = w.path_begin[e]; p < w.path_begin[e + 1]; ++p) {
      const int r = w.path_v[p];
      const int ri = w.module_of_v[r];
      const int lr = w.local_of_v[r];
      const int yr = model.yd_offset[ri];
      const Vector6& sr = data.tree.S_world[r];
      if (w.serial[ri] != 0) {
        for (int k = 0; k < m; ++k) {
          const double d = dot6(sr, w.F_exit[fe + k]);
          Hy(yr + lr, y0 + k) += d;
          Hy(y0 + k, yr + lr) += d;
        }
        continue;
      }
      const MatrixX& GR = data.modules[ri].G;
      for (int k = 0; k < m; ++k) {
        const double d = dot6(sr, w.F_exit[fe + k]);
        for (Eigen::Index kk = 0; kk < GR.cols(); ++kk) {
          Hy(yr + kk, y0 + k) += GR(lr, kk) * d;
          Hy(y0 + k, yr + kk) += GR(lr, kk) * d;
        }
      }
    }
  }
}

void projectColumns(const HybridModel& model, HybridData& data) {
  const Model& t = model.tree;
  ProjectedInertiaWorkspace& w = data.projected;
  compositeColumns(t, data.tree, w);
  MatrixX& Hy = data.Hy;
  // Zero first: the blocks accumulate over pairs and over the exits' root paths.
  Hy.setZero();
  for (int ci = 0; ci < model.moduleCount(); ++ci) {
    if (model.modules[ci]->n() == 0) continue;
    diagonalBlock(t, data.tree, w, ci, model.v_offset[ci], model.yd_offset[ci], data.modules[ci].G, Hy);
    couplingBlocks(model, data, w, ci, Hy);
  }
}

}  // namespace

void projectedMassMatrixAndRnea(const HybridModel& model, HybridData& data, const ExternalForces* f_ext) {
  placeAndWorldRnea(model.tree, data.tree, data.q, data.qd, data.qdd, f_ext);
  projectColumns(model, data);
}

void projectedMassMatrix(const HybridModel& model, HybridData& data) {
  placeBodies(model.tree, data.tree, data.q);
  projectColumns(model, data);
}

}  // namespace spindle::detail
