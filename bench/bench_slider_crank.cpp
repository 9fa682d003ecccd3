// The 3D slider-crank of book §7.1.5 (models/spindle/slider_crank): one loop closure per call —
// γ, G and g — analytical (SU and SS) against the NUMERICAL twin of the SU variant (Newton on the
// spherical cut at the slider, warm-started from the previous call), and the whole model's
// inverse dynamics for both. The book reports only that the analytical solver was "much faster"
// than ADAMS; this measures it for spindle's own solvers.
//
//   build/dev/bin/bench_slider_crank --benchmark_repetitions=7 --benchmark_report_aggregates_only=true
//
// Each call takes the next of 64 random crank angles over a full turn and a random crank rate.

#include <benchmark/benchmark.h>

#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "spindle/hybrid/algorithms.hpp"
#include "spindle/hybrid/hybrid_data.hpp"
#include "spindle/hybrid/hybrid_model.hpp"

namespace {

using namespace spindle;

std::string modelPath(const std::string& name) {
  return std::string(SPINDLE_MODELS_DIR) + "/spindle/slider_crank/" + name;
}

struct Mechanism {
  HybridModel model;
  std::vector<VectorX> y, yd;
};

Mechanism load(const std::string& urdf, const std::string& yml) {
  Mechanism m{loadHybridModel(modelPath(urdf), modelPath(yml)), {}, {}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi), rate(-1.0, 1.0);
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

void BM_InverseDynamics(benchmark::State& state, const Mechanism* m) {
  HybridData d(m->model);
  const VectorX ydd = VectorX::Constant(1, 2.0 * std::numbers::pi);
  std::size_t k = 0;
  for (auto _ : state) {
    inverseDynamics(m->model, d, m->y[k], m->yd[k], ydd);
    benchmark::DoNotOptimize(d.tau_u.data());
    k = (k + 1) % m->y.size();
  }
}

}  // namespace

int main(int argc, char** argv) {
  static std::vector<Mechanism> mechanisms;
  mechanisms.reserve(3);
  mechanisms.push_back(load("slider_crank_su.urdf", "slider_crank_su.yml"));
  mechanisms.push_back(load("slider_crank_ss.urdf", "slider_crank_ss.yml"));
  mechanisms.push_back(load("slider_crank_su.urdf", "slider_crank_su_numerical.yml"));
  const char* names[] = {"SU/analytical", "SS/analytical", "SU/numerical"};
  for (int i = 0; i < 3; ++i) {
    benchmark::RegisterBenchmark((std::string("BM_Closure/3D-SLIDER-CRANK/") + names[i]).c_str(), BM_Closure,
                                 &mechanisms[i]);
    benchmark::RegisterBenchmark((std::string("BM_InverseDynamics/3D-SLIDER-CRANK/") + names[i]).c_str(),
                                 BM_InverseDynamics, &mechanisms[i]);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
