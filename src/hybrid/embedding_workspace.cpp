#include "spindle/hybrid/embedding_workspace.hpp"

#include <algorithm>

#include "spindle/hybrid/hybrid_model.hpp"

namespace spindle {

void EmbeddingWorkspace::build(const HybridModel& model) {
  const Model& t = model.tree;
  std::vector<int> body_of_v(t.nv, 0);
  for (int b = 1; b < t.nbodies; ++b) {
    for (int k = 0; k < t.joint_nv[b]; ++k) body_of_v[t.idx_v[b] + k] = b;
  }

  nodes.clear();
  unsupported.clear();
  body_col.assign(t.nbodies, 0);
  T.assign(t.nbodies, SE3::Identity());
  c.assign(t.nbodies, Motion::Zero());
  L.clear();
  K.clear();
  int cols = 0;
  int max_m = 0;
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    if (mod.n() == 0) continue;
    const int first = body_of_v[model.v_offset[i]];
    const int last = body_of_v[model.v_offset[i] + mod.n() - 1];
    if (mod.isSerial()) {
      for (int b = first; b <= last; ++b) {
        EmbeddingNode node;
        node.module = i;
        node.first_body = b;
        node.handle = t.parent[b];
        node.m = t.joint_nv[b];
        node.yd = model.yd_offset[i] + (t.idx_v[b] - model.v_offset[i]);
        nodes.push_back(node);
      }
      continue;
    }
    EmbeddingNode node;
    node.module = i;
    node.first_body = first;
    node.bodies = last - first + 1;
    node.m = mod.m();
    node.yd = model.yd_offset[i];
    node.embedded = true;
    node.handle = -1;
    // The tree numbers a module's joints consecutively (HybridModel); its bodies outside-first.
    for (int b = first; b <= last; ++b) {
      const int p = t.parent[b];
      if (p >= first) continue;
      if (node.handle < 0) {
        node.handle = p;
      } else if (p != node.handle && unsupported.empty()) {
        unsupported = "module '" + mod.spec().label() + "' hangs from two bodies ('" + t.body_name[node.handle] +
                      "' and '" + t.body_name[p] + "'); constraint embedding needs a single parent body";
      }
    }
    if (node.handle < 0) node.handle = 0;
    for (int b = first; b <= last; ++b) {
      body_col[b] = cols;
      cols += node.m;
    }
    node.factor = static_cast<int>(L.size());
    L.emplace_back(MatrixX::Zero(node.m, node.m));
    K.emplace_back(MatrixX::Zero(node.m, 6));
    max_m = std::max(max_m, node.m);
    nodes.push_back(node);
  }
  J = Matrix6X::Zero(6, cols);
  F = Matrix6X::Zero(6, cols);
  z = VectorX::Zero(model.m);
  tau_y = VectorX::Zero(model.m);
  w = VectorX::Zero(model.m);
  yd_zero = VectorX::Zero(model.m);
  UA = Matrix6X::Zero(6, max_m);
}

}  // namespace spindle
