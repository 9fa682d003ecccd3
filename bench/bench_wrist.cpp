// Timing of the RH5v2 wrist closure (2-SU[RRPR]+1U): γ, G = ∂q/∂y and g = Ġ ẏ per call, the
// analytical module against the NUMERICAL module on the same URDF (surrpr2u1NumericalSpec: revolute
// cut joints at the rod ends and the coupler ends), and the forward map u → y.
//
//   build/dev/bench/bench_wrist --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// "random": each call takes the next of 64 random y within 60 % of the U joints' URDF limits (the
// numerical module's Newton starts from the previous, unrelated state). "tracking": consecutive
// states 1 ms apart along a smooth motion, as in a control loop.

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "spindle/io/urdf.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/surrpr2u1.hpp"

namespace {

using namespace spindle;

ModuleSpec wristSpec() {
  ModuleSpec spec;
  spec.name = "rh5v2_wrist";
  spec.type = "2SURRPR+1U";
  spec.contextual_name = "left_wrist_joint";
  spec.file_path = std::string(SPINDLE_MODELS_DIR) + "/arc-opt-wbc/models/rh5v2/hyrodyn/left_wrist_mechanism.urdf";
  const std::string w = "ALWrist";
  spec.spanning_tree = {w + "Pitch", w + "Yaw", w + "BL4", w + "BL3",  w + "BL0", w + "BL2",  w + "BR4", w + "BR3",
                        w + "BR0",   w + "BR2", w + "AL1", w + "ActL", w + "AR1", w + "ActR", w + "BL1", w + "BR1"};
  spec.independent = {w + "Pitch", w + "Yaw"};
  spec.active = {w + "ActL", w + "ActR"};
  return spec;
}

struct States {
  std::vector<VectorX> random, track;
  VectorX yd;
};

const States& states() {
  static const States s = [] {
    States out;
    const ModuleSpec spec = wristSpec();
    const Model model = loadUrdf(spec.file_path);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double lo[2], hi[2];
    for (int j = 0; j < 2; ++j) {
      const JointLimits& l = model.limits[model.jointIndex(spec.independent[j])];
      lo[j] = 0.6 * l.lower;
      hi[j] = 0.6 * l.upper;
    }
    for (int i = 0; i < 64; ++i) {
      VectorX y(2);
      y << lo[0] + (hi[0] - lo[0]) * u(rng), lo[1] + (hi[1] - lo[1]) * u(rng);
      out.random.push_back(y);
      const double t = 1e-3 * i;
      VectorX yt(2);
      yt << 0.4 * std::sin(2.0 * t), 0.3 * std::cos(3.0 * t);
      out.track.push_back(yt);
    }
    out.yd = VectorX(2);
    out.yd << 0.7, -0.4;
    return out;
  }();
  return s;
}

SubmechanismPtr analytical() {
  static const SubmechanismPtr m = std::make_shared<Surrpr2u1Module>(wristSpec(), "bench");
  return m;
}

SubmechanismPtr numerical() {
  static const SubmechanismPtr m =
      std::make_shared<NumericalModule>(surrpr2u1NumericalSpec(wristSpec(), "bench"), "bench");
  return m;
}

void runClosure(benchmark::State& st, const SubmechanismPtr& mod, const std::vector<VectorX>& ys) {
  ModuleState s = mod->createState();
  const VectorX& yd = states().yd;
  std::size_t i = 0;
  for (auto _ : st) {
    mod->closure(ys[i], yd, s);
    benchmark::DoNotOptimize(s.g.data());
    i = (i + 1) % ys.size();
  }
}

void BM_WristClosure_Analytical_Random(benchmark::State& st) { runClosure(st, analytical(), states().random); }
void BM_WristClosure_Numerical_Random(benchmark::State& st) { runClosure(st, numerical(), states().random); }
void BM_WristClosure_Analytical_Tracking(benchmark::State& st) { runClosure(st, analytical(), states().track); }
void BM_WristClosure_Numerical_Tracking(benchmark::State& st) { runClosure(st, numerical(), states().track); }

void BM_WristForwardMap_Analytical_Tracking(benchmark::State& st) {
  const auto& mod = dynamic_cast<const Surrpr2u1Module&>(*analytical());
  std::vector<VectorX> us;
  for (const VectorX& y : states().track) us.emplace_back(mod.actuated(y));
  ModuleState s = mod.createState();
  std::size_t i = 0;
  for (auto _ : st) {
    mod.independentFromActuated(us[i], s);
    benchmark::DoNotOptimize(s.y.data());
    i = (i + 1) % us.size();
  }
}

BENCHMARK(BM_WristClosure_Analytical_Random);
BENCHMARK(BM_WristClosure_Numerical_Random);
BENCHMARK(BM_WristClosure_Analytical_Tracking);
BENCHMARK(BM_WristClosure_Numerical_Tracking);
BENCHMARK(BM_WristForwardMap_Analytical_Tracking);

}  // namespace

BENCHMARK_MAIN();
