// Timing of the 3-RUS orientation mechanism's loop closure (models/spindle/rus3): γ, G and g per
// call, the analytical module against its NUMERICAL twin (spherical cut joints) on the same URDF,
// the forward map u → y (damped Newton on the closed-form IK, warm-started) and the assembly-mode
// enumeration (Newton from 16³ seeds).
//
//   build/dev/bench/bench_rus3 [--benchmark_repetitions=5 --benchmark_report_aggregates_only=true]
//
// "random": each call takes the next of 64 random orientations within ±25°, so the NUMERICAL
// module's Newton solve starts from an unrelated pose. "tracking": consecutive orientations 1 ms
// apart along a smooth motion, as in a control loop (a close warm start).

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "spindle/io/submechanism_file.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/registry.hpp"
#include "spindle/submechanisms/rus3.hpp"

namespace {

using namespace spindle;

std::string modelPath(const std::string& relative) { return std::string(SPINDLE_MODELS_DIR) + "/" + relative; }

SubmechanismPtr load(const std::string& yml) {
  const SubmechanismFile f = loadSubmechanismFile(modelPath(yml));
  return createSubmechanism(f.modules.at(0), f.path);
}

const SubmechanismPtr& module(bool analytical) {
  static const SubmechanismPtr a = load("spindle/rus3/rus3_wrist.yml");
  static const SubmechanismPtr n = load("spindle/rus3/rus3_wrist_numerical.yml");
  return analytical ? a : n;
}

const Rus3Module& rus3() { return dynamic_cast<const Rus3Module&>(*module(true)); }

std::vector<VectorX> randomOrientations() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<VectorX> out;
  for (int k = 0; k < 64; ++k) {
    VectorX y(3);
    for (int i = 0; i < 3; ++i) y[i] = 25.0 * M_PI / 180.0 * u(rng);
    out.push_back(y);
  }
  return out;
}

std::vector<VectorX> trackingOrientations() {
  std::vector<VectorX> out;
  for (int k = 0; k < 1000; ++k) {
    const double t = 1e-3 * k;
    VectorX y(3);
    for (int i = 0; i < 3; ++i) y[i] = 0.3 * std::sin(2.0 * M_PI * (0.5 + 0.1 * i) * t + i);
    out.push_back(y);
  }
  return out;
}

void closure(benchmark::State& state, const Submechanism& mod, bool tracking) {
  const std::vector<VectorX> ys = tracking ? trackingOrientations() : randomOrientations();
  const VectorX yd = VectorX::Constant(3, 0.3);
  ModuleState s = mod.createState();
  std::size_t k = 0;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): Google Benchmark's loop
    mod.closure(ys[k], yd, s);
    benchmark::DoNotOptimize(s.g.data());
    k = k + 1 == ys.size() ? 0 : k + 1;
  }
}

void forwardMap(benchmark::State& state, bool analytical) {
  const Submechanism& mod = *module(analytical);
  std::vector<VectorX> us;
  for (const VectorX& y : trackingOrientations()) us.emplace_back(rus3().actuated(y));
  ModuleState s = mod.createState();
  std::size_t k = 0;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): Google Benchmark's loop
    mod.independentFromActuated(us[k], s);
    benchmark::DoNotOptimize(s.y.data());
    k = k + 1 == us.size() ? 0 : k + 1;
  }
}

void BM_Rus3Closure_Analytical_Random(benchmark::State& s) { closure(s, *module(true), false); }
void BM_Rus3Closure_Numerical_Random(benchmark::State& s) { closure(s, *module(false), false); }
void BM_Rus3Closure_Analytical_Tracking(benchmark::State& s) { closure(s, *module(true), true); }
void BM_Rus3Closure_Numerical_Tracking(benchmark::State& s) { closure(s, *module(false), true); }
void BM_Rus3ForwardMap_Analytical_Tracking(benchmark::State& s) { forwardMap(s, true); }
void BM_Rus3ForwardMap_Numerical_Tracking(benchmark::State& s) { forwardMap(s, false); }

void BM_Rus3AssemblyModes_16(benchmark::State& state) {
  const Vector3 u = rus3().actuated(Vector3(-0.3, 0.35, 0.4));
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): Google Benchmark's loop
    const std::vector<VectorX> modes = rus3().assemblyModes(u);
    benchmark::DoNotOptimize(modes.data());
  }
}

}  // namespace

BENCHMARK(BM_Rus3Closure_Analytical_Random);
BENCHMARK(BM_Rus3Closure_Numerical_Random);
BENCHMARK(BM_Rus3Closure_Analytical_Tracking);
BENCHMARK(BM_Rus3Closure_Numerical_Tracking);
BENCHMARK(BM_Rus3ForwardMap_Analytical_Tracking);
BENCHMARK(BM_Rus3ForwardMap_Numerical_Tracking);
BENCHMARK(BM_Rus3AssemblyModes_16)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
