#include "hybrid_models.hpp"

#include <cmath>

#include "spindle/algorithms/configuration.hpp"
#include "test_models.hpp"

namespace spindle::test {

const std::vector<NamedHybrid>& hybridModels() {
  static const std::vector<NamedHybrid> models = [] {
    std::vector<NamedHybrid> m;
    const std::string rh5 = "arc-opt-wbc/models/rh5/";
    m.push_back({"rh5_leg_numerical", loadHybridModel(modelPath(rh5 + "urdf/rh5_single_leg_hybrid.urdf"),
                                                      modelPath("spindle/rh5_single_leg_numerical.yml"))});
    return m;
  }();
  return models;
}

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
    for (int k = 0; k < mod.m(); ++k) {
      const int body = hm.tree.jointIndex(mod.spec().independent[k]);
      const JointLimits& L = hm.tree.limits[body];
      const double lo = std::isfinite(L.lower) ? L.lower : -1.0, hi = std::isfinite(L.upper) ? L.upper : 1.0;
      const double mid = std::clamp(0.0, lo, hi);
      std::uniform_real_distribution<double> d(mid + scale * (lo - mid), mid + scale * (hi - mid));
      y[hm.y_offset[i] + k] = d(rng);
    }
  }
  return y;
}

}  // namespace spindle::test
