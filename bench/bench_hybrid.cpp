// Timing of the hybrid algorithms (book §18.4.2): system state, inverse dynamics and forward
// dynamics of the RH5 leg and legs, with analytical and with NUMERICAL modules.
//
//   build/native/bench/bench_hybrid [--benchmark_filter=InverseDynamics]
//
// "random": each call takes the next of 64 random independent-joint states within the joint limits
// (shrunk to the mechanisms' workspaces), so numerical modules pay for a cold-ish Newton solve from
// the previous, unrelated state. "tracking": consecutive states 1 ms apart along a smooth motion,
// as in a control loop, where the warm start is close.
//
// BM_ModuleClosure/<case>/<module>: one module's loop closure γ, G = ∂q/∂y and g (the q̈ bias)
// alone, as systemState calls it, on the same states (the module's slice of y and ẏ). The RH5
// leg's spanning tree has the ankle's rods through their S joints; .../left_ankle_joint@LLAnkle.urdf
// is the same module built from DFKI's module URDF, whose Act1 misses its S joint by 30 µm (the
// closed form polished by Newton steps).

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "spindle/error.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "spindle/hybrid/forward_dynamics.hpp"
#include "spindle/submechanisms/registry.hpp"

namespace {

using namespace spindle;

struct Case {
  std::string name;
  HybridModel model;
  std::unique_ptr<HybridData> data;
  std::vector<VectorX> y_random, y_track;
  VectorX yd, ydd, tau_u;
};

std::string modelPath(const std::string& relative) { return std::string(SPINDLE_MODELS_DIR) + "/" + relative; }

// Independent coordinates within ±0.3 of the joint range around the reference (and ±0.3 rad).
VectorX sampleY(const HybridModel& hm, std::mt19937& rng) {
  VectorX y = hm.neutralY();
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    if (mod.nqy() != mod.m()) continue;  // free flyer stays at the origin
    for (int k = 0; k < mod.m(); ++k) {
      const JointLimits& L = hm.tree.limits[hm.tree.jointIndex(mod.spec().independent[k])];
      const double lo = std::max(-0.3, 0.3 * std::max(L.lower, -1.0)), hi = std::min(0.3, 0.3 * std::min(L.upper, 1.0));
      std::uniform_real_distribution<double> d(std::min(lo, hi), std::max(lo, hi));
      y[hm.y_offset[i] + k] = d(rng);
    }
  }
  return y;
}

std::vector<std::unique_ptr<Case>>& cases() {
  static std::vector<std::unique_ptr<Case>> all;
  return all;
}

void addCase(const std::string& name, const std::string& urdf, const std::string& yml) {
  auto c = std::make_unique<Case>();
  c->name = name;
  try {
    c->model = loadHybridModel(modelPath(urdf), modelPath(yml));
  } catch (const Error& e) {
    std::fprintf(stderr, "bench_hybrid: skipping %s: %s\n", name.c_str(), e.what());
    return;
  }
  c->data = std::make_unique<HybridData>(c->model);
  std::mt19937 rng(20241212u);
  for (int k = 0; k < 64; ++k) c->y_random.push_back(sampleY(c->model, rng));
  // A smooth motion: y(t) = ȳ sin(2π t), sampled every millisecond.
  const VectorX amp = sampleY(c->model, rng) - c->model.neutralY();
  for (int k = 0; k < 1000; ++k) c->y_track.push_back(c->model.neutralY() + amp * std::sin(2.0 * M_PI * k / 1000.0));
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  c->yd = VectorX::NullaryExpr(c->model.m, [&] { return d(rng); });
  c->ydd = VectorX::NullaryExpr(c->model.m, [&] { return d(rng); });
  c->tau_u = VectorX::NullaryExpr(c->model.p, [&] { return d(rng); });
  cases().push_back(std::move(c));
}

template <typename F>
void run(benchmark::State& state, const std::vector<VectorX>& ys, F&& f) {
  std::size_t k = 0;
  for (auto _ : state) {
    f(ys[k]);
    k = (k + 1) % ys.size();
    benchmark::ClobberMemory();
  }
}

void BM_SystemState(benchmark::State& s, Case* c, bool random) {
  run(s, random ? c->y_random : c->y_track,
      [&](const VectorX& y) { systemState(c->model, *c->data, y, c->yd, c->ydd); });
}
void BM_InverseDynamics(benchmark::State& s, Case* c, bool random) {
  run(s, random ? c->y_random : c->y_track,
      [&](const VectorX& y) { inverseDynamics(c->model, *c->data, y, c->yd, c->ydd); });
}
void BM_ForwardDynamics(benchmark::State& s, Case* c, bool random, ForwardDynamicsMethod method) {
  // The implicit method builds its cut-joint workspace on the first call: not part of the cost.
  forwardDynamics(c->model, *c->data, c->y_random.front(), c->yd, c->tau_u, method);
  run(s, random ? c->y_random : c->y_track,
      [&](const VectorX& y) { forwardDynamics(c->model, *c->data, y, c->yd, c->tau_u, method); });
}

// Module `module` of c, or `replacement` (a module of the same joints) in its place.
void BM_ModuleClosure(benchmark::State& s, Case* c, bool random, int module, SubmechanismPtr replacement) {
  const HybridModel& hm = c->model;
  const Submechanism& mod = replacement ? *replacement : *hm.modules[module];
  ModuleState ms = mod.createState();
  const int oy = hm.y_offset[module], od = hm.yd_offset[module];
  run(s, random ? c->y_random : c->y_track,
      [&](const VectorX& y) { mod.closure(y.segment(oy, mod.nqy()), c->yd.segment(od, mod.m()), ms); });
}

}  // namespace

int main(int argc, char** argv) {
  const std::string rh5 = "arc-opt-wbc/models/rh5/";
  addCase("rh5_leg_analytical", rh5 + "urdf/rh5_single_leg_hybrid.urdf", rh5 + "hyrodyn/rh5_single_leg_hybrid.yml");
  addCase("rh5_leg_numerical", rh5 + "urdf/rh5_single_leg_hybrid.urdf", "spindle/rh5_single_leg_numerical.yml");
  addCase("rh5_legs_analytical", rh5 + "urdf/rh5_legs_hybrid.urdf", rh5 + "hyrodyn/rh5_legs_hybrid.yml");
  addCase("rh5_legs_numerical", rh5 + "urdf/rh5_legs_hybrid.urdf", "spindle/rh5_legs_numerical.yml");
  addCase("rh5_full_analytical", rh5 + "urdf/rh5_hybrid.urdf", rh5 + "hyrodyn/rh5_hybrid.yml");
  for (const auto& c : cases()) {
    for (bool random : {true, false}) {
      const std::string suffix = c->name + (random ? "/random" : "/tracking");
      benchmark::RegisterBenchmark(("BM_SystemState/" + suffix).c_str(), BM_SystemState, c.get(), random);
      benchmark::RegisterBenchmark(("BM_InverseDynamics/" + suffix).c_str(), BM_InverseDynamics, c.get(), random);
      for (ForwardDynamicsMethod method :
           {ForwardDynamicsMethod::Direct, ForwardDynamicsMethod::Embedding, ForwardDynamicsMethod::Implicit}) {
        const std::string name = "BM_ForwardDynamics_" + forwardDynamicsMethodName(method) + "/" + suffix;
        benchmark::RegisterBenchmark(name.c_str(), BM_ForwardDynamics, c.get(), random, method);
      }
      // The modules of the single leg one by one (the legs and the full RH5 repeat them).
      if (c->name != "rh5_leg_analytical") continue;
      for (int i = 0; i < c->model.moduleCount(); ++i) {
        const Submechanism& mod = *c->model.modules[i];
        if (mod.isSerial()) continue;
        const std::string& label = mod.spec().contextual_name.empty() ? mod.spec().name : mod.spec().contextual_name;
        const std::string mode = random ? "/random" : "/tracking";
        benchmark::RegisterBenchmark(("BM_ModuleClosure/" + c->name + "/" + label + mode).c_str(), BM_ModuleClosure,
                                     c.get(), random, i, SubmechanismPtr());
        if (mod.typeName() != "2-SPRR+1U") continue;
        ModuleSpec spec = mod.spec();
        spec.file_path = modelPath(rh5 + "hyrodyn/LLAnkle.urdf");
        SubmechanismPtr own;
        try {
          own = createSubmechanism(spec, "bench_hybrid");
        } catch (const Error& e) {
          std::fprintf(stderr, "bench_hybrid: skipping the LLAnkle.urdf ankle: %s\n", e.what());
          continue;
        }
        benchmark::RegisterBenchmark(("BM_ModuleClosure/" + c->name + "/" + label + "@LLAnkle.urdf" + mode).c_str(),
                                     BM_ModuleClosure, c.get(), random, i, own);
      }
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
