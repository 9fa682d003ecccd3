#include "hybrid_models.hpp"

#include <cmath>
#include <map>

#include "spindle/error.hpp"

#include "spindle/algorithms/configuration.hpp"
#include "test_models.hpp"

namespace spindle::test {

const std::vector<NamedHybrid>& hybridModels() {
  static const std::vector<NamedHybrid> models = [] {
    std::vector<NamedHybrid> m;
    const std::string rh5 = "arc-opt-wbc/models/rh5/";
    m.push_back({"rh5_leg_numerical", loadHybridModel(modelPath(rh5 + "urdf/rh5_single_leg_hybrid.urdf"),
                                                      modelPath("spindle/rh5_single_leg_numerical.yml"))});
    m.push_back({"rh5_leg_analytical", loadHybridModel(modelPath(rh5 + "urdf/rh5_single_leg_hybrid.urdf"),
                                                       modelPath(rh5 + "hyrodyn/rh5_single_leg_hybrid.yml"))});
    m.push_back({"rh5_legs_analytical", loadHybridModel(modelPath(rh5 + "urdf/rh5_legs_hybrid.urdf"),
                                                        modelPath(rh5 + "hyrodyn/rh5_legs_hybrid.yml"))});
    m.push_back({"rh5_legs_numerical", loadHybridModel(modelPath(rh5 + "urdf/rh5_legs_hybrid.urdf"),
                                                       modelPath("spindle/rh5_legs_numerical.yml"))});
    m.push_back({"rh5_leg_dfki_analytical", loadHybridModel(modelPath("dfki-hyrodyn/robot/leg/urdf/leg.urdf"),
                                                            modelPath(rh5 + "hyrodyn/rh5_single_leg_hybrid.yml"))});
    m.push_back({"rh5_leg_tree_numerical", loadHybridModel(modelPath("dfki-hyrodyn/robot/leg/urdf/leg.urdf"),
                                                           modelPath("spindle/rh5_leg_tree_numerical.yml"))});
    // HyPer-2's knee and ankle cut joints enter the loop constraints only at second order; spindle
    // holds them at zero (a warning says so). Far from the reference the published geometry (rounded
    // to a few digits) would need them to move by ~1e-6 to close exactly, and the closure reports
    // that as non-convergence; the tests stay within 30 % of each module's reach.
    const std::string hy = "arc-opt-wbc/models/hyper-2/submechanisms/";
    m.push_back(
        {"hyper2", loadHybridModel(modelPath(hy + "HyPer-2_full.urdf"), modelPath(hy + "submechanisms.yml")), 0.3});
    m.push_back(
        {"hyper2_floating",
         loadHybridModel(modelPath(hy + "HyPer-2_full.urdf"), modelPath(hy + "submechanisms_floating_base.yml")), 0.3});
    return m;
  }();
  return models;
}

namespace {
// How far each independent coordinate of a module can move from the reference, one at a time,
// within its joint limits (capped at ±1 rad or m): published limits of parallel modules are often
// ±π, far beyond what the mechanism can reach.
std::vector<std::pair<double, double>> probeRanges(const HybridModel& hm, int i) {
  const Submechanism& mod = *hm.modules[i];
  std::vector<std::pair<double, double>> out;
  for (int k = 0; k < mod.m(); ++k) {
    const JointLimits& L = hm.tree.limits[hm.tree.jointIndex(mod.spec().independent[k])];
    double ends[2] = {0.0, 0.0};
    for (int side = 0; side < 2; ++side) {
      const double sgn = side == 0 ? -1.0 : 1.0;
      const double limit = std::min(1.0, std::abs(side == 0 ? L.lower : L.upper));
      ModuleState s = mod.createState();
      VectorX y = s.y;
      for (double t = 0.02; t <= limit + 1e-12; t += 0.02) {
        y[k] = sgn * t;
        try {
          mod.closure(y, VectorX::Zero(mod.m()), s);
          ends[side] = y[k];
        } catch (const Error&) {
          break;
        }
      }
    }
    out.emplace_back(ends[0], ends[1]);
  }
  return out;
}

const std::vector<std::pair<double, double>>& reachableRanges(const HybridModel& hm, int i) {
  static std::map<std::pair<const HybridModel*, int>, std::vector<std::pair<double, double>>> cache;
  auto key = std::make_pair(&hm, i);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, probeRanges(hm, i)).first;
  return it->second;
}
}  // namespace

VectorX randomY(const HybridModel& hm, std::mt19937& rng, double scale) {
  VectorX y = hm.neutralY();
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    if (mod.nqy() != mod.m()) {  // free flyer, the tree's first joint: a random pose near the origin
      VectorX v = VectorX::Zero(hm.n());
      for (int k = 0; k < 6; ++k) v[hm.v_offset[i] + k] = unit(rng);
      y.segment(hm.y_offset[i], 7) = integrate(hm.tree, hm.tree.neutral(), v).segment(hm.q_offset[i], 7);
      continue;
    }
    const auto& range = reachableRanges(hm, i);
    for (int k = 0; k < mod.m(); ++k) {
      std::uniform_real_distribution<double> d(scale * range[k].first, scale * range[k].second);
      y[hm.y_offset[i] + k] = d(rng);
    }
  }
  return y;
}

}  // namespace spindle::test
