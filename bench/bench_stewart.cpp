// Timing of the Stewart–Gough platforms' loop closure (models/spindle/stewart, 6-UPS, and
// models/spindle/stewart_rus, 6-RUS): γ, G and g per call, the analytical module against its
// NUMERICAL twin (spherical cut joints), and the 6-UPS forward map u → y (Newton on the
// closed-form IK), and assemblyModes (every assembly mode by polynomial continuation, 4096
// paths) of both modules.
//
//   build/dev/bench/bench_stewart [--benchmark_repetitions=5 --benchmark_report_aggregates_only=true]
//
// "random": each call takes the next of 64 random poses within ±2 cm / ±10°, so the NUMERICAL
// module's Newton solve starts from an unrelated pose. "tracking": consecutive poses 1 ms apart
// along a smooth motion, as in a control loop (a close warm start).

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "spindle/io/submechanism_file.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/registry.hpp"
#include "spindle/submechanisms/rus6.hpp"
#include "spindle/submechanisms/ups6.hpp"

namespace {

using namespace spindle;

std::string modelPath(const std::string& relative) { return std::string(SPINDLE_MODELS_DIR) + "/" + relative; }

SubmechanismPtr load(const std::string& yml) {
  const SubmechanismFile f = loadSubmechanismFile(modelPath(yml));
  return createSubmechanism(f.modules.at(0), f.path);
}

const SubmechanismPtr& module(bool analytical) {
  static const SubmechanismPtr a = load("spindle/stewart/stewart_6ups.yml");
  static const SubmechanismPtr n = load("spindle/stewart/stewart_6ups_numerical.yml");
  return analytical ? a : n;
}

const SubmechanismPtr& rusModule(bool analytical) {
  static const SubmechanismPtr a = load("spindle/stewart_rus/stewart_6rus.yml");
  static const SubmechanismPtr n = load("spindle/stewart_rus/stewart_6rus_numerical.yml");
  return analytical ? a : n;
}

std::vector<VectorX> randomPoses() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<VectorX> out;
  for (int k = 0; k < 64; ++k) {
    VectorX y(6);
    for (int i = 0; i < 6; ++i) y[i] = (i < 3 ? 0.02 : 10.0 * M_PI / 180.0) * u(rng);
    out.push_back(y);
  }
  return out;
}

std::vector<VectorX> trackingPoses() {
  std::vector<VectorX> out;
  for (int k = 0; k < 1000; ++k) {
    const double t = 1e-3 * k;
    VectorX y(6);
    for (int i = 0; i < 6; ++i) y[i] = (i < 3 ? 0.015 : 0.12) * std::sin(2.0 * M_PI * (0.5 + 0.1 * i) * t + i);
    out.push_back(y);
  }
  return out;
}

void closure(benchmark::State& state, const Submechanism& mod, bool tracking) {
  const std::vector<VectorX> ys = tracking ? trackingPoses() : randomPoses();
  const VectorX yd = VectorX::Constant(6, 0.3);
  ModuleState s = mod.createState();
  std::size_t k = 0;
  for (auto _ : state) {
    mod.closure(ys[k], yd, s);
    benchmark::DoNotOptimize(s.g.data());
    k = k + 1 == ys.size() ? 0 : k + 1;
  }
}

void forwardMap(benchmark::State& state, bool analytical) {
  const Submechanism& mod = *module(analytical);
  const std::vector<VectorX> ys = trackingPoses();
  std::vector<VectorX> us;
  const auto& ups = dynamic_cast<const Ups6Module&>(*module(true));
  for (const VectorX& y : ys) us.emplace_back(ups.actuated(y));
  ModuleState s = mod.createState();
  std::size_t k = 0;
  for (auto _ : state) {
    mod.independentFromActuated(us[k], s);
    benchmark::DoNotOptimize(s.y.data());
    k = k + 1 == us.size() ? 0 : k + 1;
  }
}

void assemblyModes(benchmark::State& state, const Submechanism& mod, const VectorX& u) {
  for (auto _ : state) {
    std::vector<VectorX> modes = mod.assemblyModes(u);
    benchmark::DoNotOptimize(modes.data());
  }
}

void BM_StewartAssemblyModes(benchmark::State& s) {
  const auto& ups = dynamic_cast<const Ups6Module&>(*module(true));
  assemblyModes(s, ups, ups.actuated(randomPoses()[0]));
}
void BM_Stewart6RusAssemblyModes(benchmark::State& s) {
  const auto& rus = dynamic_cast<const Rus6Module&>(*rusModule(true));
  assemblyModes(s, rus, rus.actuated(randomPoses()[0]));
}

void BM_StewartClosure_Analytical_Random(benchmark::State& s) { closure(s, *module(true), false); }
void BM_StewartClosure_Numerical_Random(benchmark::State& s) { closure(s, *module(false), false); }
void BM_StewartClosure_Analytical_Tracking(benchmark::State& s) { closure(s, *module(true), true); }
void BM_StewartClosure_Numerical_Tracking(benchmark::State& s) { closure(s, *module(false), true); }
void BM_Stewart6RusClosure_Analytical_Random(benchmark::State& s) { closure(s, *rusModule(true), false); }
void BM_Stewart6RusClosure_Numerical_Random(benchmark::State& s) { closure(s, *rusModule(false), false); }
void BM_StewartForwardMap_Analytical_Tracking(benchmark::State& s) { forwardMap(s, true); }
void BM_StewartForwardMap_Numerical_Tracking(benchmark::State& s) { forwardMap(s, false); }

}  // namespace

BENCHMARK(BM_StewartClosure_Analytical_Random);
BENCHMARK(BM_StewartClosure_Numerical_Random);
BENCHMARK(BM_StewartClosure_Analytical_Tracking);
BENCHMARK(BM_StewartClosure_Numerical_Tracking);
BENCHMARK(BM_Stewart6RusClosure_Analytical_Random);
BENCHMARK(BM_Stewart6RusClosure_Numerical_Random);
BENCHMARK(BM_StewartForwardMap_Analytical_Tracking);
BENCHMARK(BM_StewartForwardMap_Numerical_Tracking);
BENCHMARK(BM_StewartAssemblyModes)->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK(BM_Stewart6RusAssemblyModes)->Unit(benchmark::kSecond)->Iterations(2);

BENCHMARK_MAIN();
