#include "spindle/hybrid/projected_inertia_workspace.hpp"

#include <algorithm>

#include "spindle/hybrid/hybrid_model.hpp"

namespace spindle {

// NOLINTNEXTLINE(readability-function-cognitive-complexity): one pass over modules, coordinates and paths
void ProjectedInertiaWorkspace::build(const HybridModel& model) {
  const Model& t = model.tree;
  std::vector<int> body_of_v(t.nv, 0);
  for (int b = 1; b < t.nbodies; ++b) {
    for (int k = 0; k < t.joint_nv[b]; ++k) body_of_v[t.idx_v[b] + k] = b;
  }
  module_of_v.assign(t.nv, 0);
  local_of_v.assign(t.nv, 0);
  exit_slot_of_v.assign(t.nv, 0);
  serial.assign(model.moduleCount(), 0);
  pair_r.clear();
  pair_a.clear();
  pair_begin.assign(1, 0);
  exit_begin.assign(1, 0);
  path_begin.assign(1, 0);
  path_v.clear();
  int max_exit_columns = 0;
  for (int i = 0; i < model.moduleCount(); ++i) {
    const Submechanism& mod = *model.modules[i];
    serial[i] = mod.isSerial() ? 1 : 0;
    const int v0 = model.v_offset[i];
    std::vector<int> exits;
    // The tree numbers a module's coordinates consecutively (HybridModel), parents first: the
    // first body on a coordinate's root path below v0 is outside the module.
    for (int a = v0; a < v0 + mod.n(); ++a) {
      module_of_v[a] = i;
      local_of_v[a] = a - v0;
      int body = body_of_v[a];
      for (int r = t.idx_v[body]; r <= a; ++r) {
        pair_r.push_back(r);
        pair_a.push_back(a);
      }
      body = t.parent[body];
      for (; body > 0 && t.idx_v[body] >= v0; body = t.parent[body]) {
        for (int r = t.idx_v[body]; r < t.idx_v[body] + t.joint_nv[body]; ++r) {
          pair_r.push_back(r);
          pair_a.push_back(a);
        }
      }
      auto it = std::find(exits.begin(), exits.end(), body);
      if (it == exits.end()) it = exits.insert(exits.end(), body);
      exit_slot_of_v[a] = static_cast<int>(it - exits.begin());
    }
    pair_begin.push_back(static_cast<int>(pair_r.size()));
    for (int e : exits) {
      for (int body = e; body > 0; body = t.parent[body]) {
        for (int r = t.idx_v[body]; r < t.idx_v[body] + t.joint_nv[body]; ++r) path_v.push_back(r);
      }
      path_begin.push_back(static_cast<int>(path_v.size()));
    }
    exit_begin.push_back(exit_begin.back() + static_cast<int>(exits.size()));
    max_exit_columns = std::max(max_exit_columns, mod.m() * static_cast<int>(exits.size()));
  }
  F.assign(t.nv, Vector6::Zero());
  F_exit.assign(max_exit_columns, Vector6::Zero());
}

}  // namespace spindle
