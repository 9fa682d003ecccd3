#pragma once
// Generated series-parallel robots: trees of RH5-knee lambda (1-RRPR) modules and serial joints,
// written as a spanning-tree URDF plus a submechanism file. Used by the constraint-embedding tests
// and by bench/bench_hybrid_chain.cpp.

#include <random>
#include <string>
#include <vector>

#include "spindle/hybrid/hybrid_model.hpp"

namespace spindle::test {

enum class ModuleKind {
  Lambda,           ///< 1-RRPR with the geometry and inertias of RH5's left knee (analytical closure)
  LambdaNumerical,  ///< the same mechanism closed by the NUMERICAL module (cut joint at the piston end)
  Revolute,         ///< one revolute joint, a serial "R" module
  ThreeR,           ///< three revolute joints in series, a serial "3R" module
};

/// One module of a generated robot, hanging from a body of an earlier module.
struct GeneratedModule {
  ModuleKind kind = ModuleKind::Lambda;
  int parent = -1;  ///< index of the module it hangs from; −1 = the base link
  /// Which body of the parent: 0 = its output link (a lambda's crank link, the last link of a 3R);
  /// for a lambda 1 = the passive link, 2 = the piston; for a 3R 1, 2 = its first, second link.
  int attach = 0;
  bool massless = false;  ///< all its links without mass and inertia (a singular node)
};

struct GeneratedRobot {
  std::vector<GeneratedModule> modules;  ///< parents before children
  bool floating_base = false;            ///< a free-flyer ("3T+3R") module carries the base link
};

/// k lambdas in series, each hanging from the previous one's crank link.
GeneratedRobot lambdaChain(int k);
/// Book §8.5: a 3R serial chain, a lambda, one revolute joint.
GeneratedRobot threeRLambdaR();
/// `count` modules of random kinds, each hanging from a random body of a random earlier module, so
/// modules get several children on different bodies and the tree branches.
GeneratedRobot randomModuleTree(std::mt19937& rng, int count, bool floating_base = false);

struct GeneratedFiles {
  std::string urdf;           ///< spanning-tree URDF text
  std::string submechanisms;  ///< submechanism YAML text; lambdas read their geometry from urdf_path
};
/// The two files of `robot`; `urdf_path` is where the URDF will be written (the 1-RRPR modules'
/// file_path).
GeneratedFiles generatedFiles(const GeneratedRobot& robot, const std::string& urdf_path);

/// Writes the files under `tag` (writeTempFile) and loads them.
HybridModel loadGenerated(const GeneratedRobot& robot, const std::string& tag);

}  // namespace spindle::test
