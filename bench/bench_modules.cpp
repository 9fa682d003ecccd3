// One module's loop closure per call — γ, G = ∂q/∂y and g = Ġ ẏ, as systemState calls it — for
// each analytical type, against a NUMERICAL module on the same URDF (Newton's method on the cut
// joints, warm-started from the previous call). Issue: analytical ≤ 200 ns per call and ≥ 5×
// faster than numerical.
//
//   build/native/bench/bench_modules [--benchmark_filter=2-SPRR]
//
// Each call takes the next of 64 random independent positions within ±50 % of the module's
// independent-joint limits (so the numerical module pays for a cold-ish Newton solve from an
// unrelated state), and a random ẏ. The mechanisms: the RH5 knee (1-RRPR, DFKI's module URDF) and
// the book's Table 4.1 ankle (2-SPRR+1U), Table 4.4 torso and Table 4.6 ankle (2-SPU+1U) from
// models/spindle/book. TRANSMISSION (the RH5's linear coupling) has no loop to close numerically
// and is timed alone.

#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "spindle/hybrid/hybrid_model.hpp"

namespace {

using namespace spindle;

std::string modelPath(const std::string& relative) { return std::string(SPINDLE_MODELS_DIR) + "/" + relative; }

struct Mechanism {
  HybridModel model;
  int module = 0;
  std::vector<VectorX> y, yd;
};

Mechanism load(const std::string& urdf, const std::string& yml, int module) {
  Mechanism m{loadHybridModel(modelPath(urdf), modelPath(yml)), module, {}, {}};
  const Submechanism& mod = *m.model.modules[module];
  std::mt19937 rng(7);
  for (int k = 0; k < 64; ++k) {
    VectorX y(mod.nqy()), yd(mod.m());
    for (int i = 0; i < mod.m(); ++i) {
      const JointLimits& L = m.model.tree.limits[m.model.tree.jointIndex(mod.spec().independent[i])];
      std::uniform_real_distribution<double> d(0.5 * L.lower, 0.5 * L.upper);
      y[i] = d(rng);
      yd[i] = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    }
    m.y.push_back(y);
    m.yd.push_back(yd);
  }
  return m;
}

void BM_Closure(benchmark::State& state, const Mechanism* m) {
  const Submechanism& mod = *m->model.modules[m->module];
  ModuleState s = mod.createState();
  std::size_t k = 0;
  for (auto _ : state) {
    mod.closure(m->y[k], m->yd[k], s);
    benchmark::DoNotOptimize(s.g.data());
    k = (k + 1) % m->y.size();
  }
}

}  // namespace

int main(int argc, char** argv) {
  struct Row {
    const char* type;
    const char* urdf;
    const char* analytical;
    const char* numerical;  // nullptr: no numerical twin
    int module;
  };
  const Row rows[] = {
      {"1-RRPR", "arc-opt-wbc/models/rh5/hyrodyn/LLKnee.urdf", "spindle/rh5_knee_lambda.yml",
       "spindle/rh5_knee_lambda_numerical.yml", 0},
      {"2-SPRR+1U", "spindle/book/ankle_2sprr1u_table_4_1.urdf", "spindle/book/ankle_2sprr1u_table_4_1.yml",
       "spindle/book/ankle_2sprr1u_table_4_1_numerical.yml", 0},
      {"2-SPU+1U/torso", "spindle/book/torso_2spu1u_table_4_4.urdf", "spindle/book/torso_2spu1u_table_4_4.yml",
       "spindle/book/torso_2spu1u_table_4_4_numerical.yml", 0},
      {"2-SPU+1U/ankle", "spindle/book/ankle_2spu1u_table_4_6.urdf", "spindle/book/ankle_2spu1u_table_4_6.yml",
       "spindle/book/ankle_2spu1u_table_4_6_numerical.yml", 0},
  };
  static std::vector<Mechanism> mechanisms;
  mechanisms.reserve(16);
  for (const Row& r : rows) {
    mechanisms.push_back(load(r.urdf, r.analytical, r.module));
    benchmark::RegisterBenchmark((std::string("BM_Closure/") + r.type + "/analytical").c_str(), BM_Closure,
                                 &mechanisms.back());
    if (!r.numerical) continue;
    mechanisms.push_back(load(r.urdf, r.numerical, r.module));
    benchmark::RegisterBenchmark((std::string("BM_Closure/") + r.type + "/numerical").c_str(), BM_Closure,
                                 &mechanisms.back());
  }
  // The RH5's TRANSMISSION module (its only one, in the full humanoid).
  const char* rh5_urdf = "arc-opt-wbc/models/rh5/urdf/rh5_hybrid.urdf";
  const char* rh5_yml = "arc-opt-wbc/models/rh5/hyrodyn/rh5_hybrid.yml";
  const HybridModel rh5 = loadHybridModel(modelPath(rh5_urdf), modelPath(rh5_yml));
  for (int i = 0; i < rh5.moduleCount(); ++i) {
    if (rh5.modules[i]->typeName() != "TRANSMISSION") continue;
    mechanisms.push_back(load(rh5_urdf, rh5_yml, i));
    benchmark::RegisterBenchmark("BM_Closure/TRANSMISSION/analytical", BM_Closure, &mechanisms.back());
    break;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
