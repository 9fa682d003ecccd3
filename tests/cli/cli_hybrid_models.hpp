#pragma once
// Bundled hybrid models the CLI tests run on: each is the list of MODEL positionals.

#include <string>
#include <vector>

#include "spindle/hybrid/hybrid_model.hpp"
#include "test_models.hpp"

namespace spindle::test {

struct HybridFiles {
  std::string urdf, yml;
  std::vector<std::string> args() const { return {urdf, yml}; }
  HybridModel load() const { return loadHybridModel(urdf, yml); }
};

/// The RH5 leg, every parallel module NUMERICAL (n = 18, m = 6, p = 6, 4 loops). Its LLHip3
/// module URDF differs from the spanning tree, which `check` reports.
inline HybridFiles rh5NumericalLeg() {
  return {modelPath("arc-opt-wbc/models/rh5/urdf/rh5_single_leg_hybrid.urdf"),
          modelPath("spindle/rh5_single_leg_numerical.yml")};
}
/// The same leg on the HyRoDyn example URDF, which has implausible link inertias.
inline HybridFiles rh5TreeNumericalLeg() {
  return {modelPath("dfki-hyrodyn/robot/leg/urdf/leg.urdf"), modelPath("spindle/rh5_leg_tree_numerical.yml")};
}
/// HyPer-2 (46/20/20/8); its knee cannot close its loops far outside its range.
inline HybridFiles hyper2() {
  const std::string dir = modelPath("arc-opt-wbc/models/hyper-2/submechanisms/");
  return {dir + "HyPer-2_full.urdf", dir + "submechanisms.yml"};
}
/// HyPer-2 on a free flyer (y has 7 + 20 positions).
inline HybridFiles hyper2Floating() {
  const std::string dir = modelPath("arc-opt-wbc/models/hyper-2/submechanisms/");
  return {dir + "HyPer-2_full.urdf", dir + "submechanisms_floating_base.yml"};
}

/// `{cmd, model..., rest...}` as one argument list.
inline std::vector<std::string> hybridArgs(const std::string& cmd, const HybridFiles& f,
                                           const std::vector<std::string>& rest = {}) {
  std::vector<std::string> args{cmd, f.urdf, f.yml};
  args.insert(args.end(), rest.begin(), rest.end());
  return args;
}

}  // namespace spindle::test
