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
  /// Fraction of each module's reach that random states use (see hybrid_models.cpp for reasons).
  double scale = 0.5;
};

/// Every hybrid model the tests run on (loaded once).
const std::vector<NamedHybrid>& hybridModels();

/// Random independent coordinates: each within `scale` times the range its module reaches from the
/// reference (moving that coordinate alone, within the joint limits).
VectorX randomY(const HybridModel& hm, std::mt19937& rng, double scale = 0.5);

}  // namespace spindle::test
