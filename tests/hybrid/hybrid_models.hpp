#pragma once
// Hybrid models shared by the hybrid tests.

#include <random>
#include <string>
#include <vector>

#include "spindle/hybrid/hybrid_model.hpp"

namespace spindle::test {

struct NamedHybrid {
  std::string name;
  HybridModel model;
};

/// Every hybrid model the tests run on (loaded once).
const std::vector<NamedHybrid>& hybridModels();

/// Random independent coordinates within the joint limits of the independent joints, shrunk
/// towards the reference configuration by `scale` (parallel modules have smaller workspaces than
/// their joint limits suggest).
VectorX randomY(const HybridModel& hm, std::mt19937& rng, double scale = 0.5);

}  // namespace spindle::test
