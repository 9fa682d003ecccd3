// The PARALLELOGRAMCHAIN closure per call — γ, G = ∂q/∂y and g = Ġ ẏ of spindle's double
// parallelogram (models/spindle/parallelogram, two four-bar loops) — analytical against its
// NUMERICAL twin (Newton's method on the two cut joints, warm-started from the previous call).
//
//   build/dev/bench/bench_parallelogram --benchmark_repetitions=7 --benchmark_report_aggregates_only=true
//
// Each call takes the next of 64 random crank angles within ±50 % of the joint limits (±1.2 rad)
// and a random ẏ, so the numerical module solves from an unrelated state.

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
  std::vector<VectorX> y, yd;
};

Mechanism load(const std::string& yml) {
  const std::string dir = "spindle/parallelogram/";
  Mechanism m{loadHybridModel(modelPath(dir + "double_parallelogram.urdf"), modelPath(dir + yml)), {}, {}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-0.6, 0.6);
  std::uniform_real_distribution<double> rate(-1.0, 1.0);
  for (int k = 0; k < 64; ++k) {
    m.y.push_back(VectorX::Constant(1, angle(rng)));
    m.yd.push_back(VectorX::Constant(1, rate(rng)));
  }
  return m;
}

void BM_Closure(benchmark::State& state, const Mechanism* m) {
  const Submechanism& mod = *m->model.modules[0];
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
  static const Mechanism analytical = load("double_parallelogram.yml");
  static const Mechanism numerical = load("double_parallelogram_numerical.yml");
  benchmark::RegisterBenchmark("BM_Closure/PARALLELOGRAMCHAIN/analytical", BM_Closure, &analytical);
  benchmark::RegisterBenchmark("BM_Closure/PARALLELOGRAMCHAIN/numerical", BM_Closure, &numerical);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
