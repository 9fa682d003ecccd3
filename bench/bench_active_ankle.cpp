// Timing of the ACTIVE ANKLE 3-R[2-SS] module's loop closure (γ, G = ∂q/∂y and g = Ġẏ in one
// call, as systemState calls it): the analytical module (Newton on the six rod equations for the
// platform pose, everything else in closed form) against the NUMERICAL twin (spherical cut joints,
// Newton on the 18 constraints) on models/spindle/active_ankle.
//
//   build/dev/bench/bench_active_ankle --benchmark_repetitions=5
//
// "random": each call takes the next of 64 random crank states within ±20° (a cold-ish warm start
// from an unrelated state); "tracking": consecutive states 1 ms apart along a smooth motion, as in
// a control loop. Also: the book's RIKM (rotative inverse) of the analytical module, and
// platformPoses (every assembly mode: Newton from a 12³ seed grid) for random crank states.

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "spindle/io/submechanism_file.hpp"
#include "spindle/submechanisms/active_ankle.hpp"
#include "spindle/submechanisms/numerical.hpp"
#include "spindle/submechanisms/registry.hpp"

namespace {

using namespace spindle;

std::string modelPath(const std::string& relative) { return std::string(SPINDLE_MODELS_DIR) + "/" + relative; }

SubmechanismPtr module(const std::string& yml) {
  const std::string path = modelPath("spindle/active_ankle/" + yml);
  return createSubmechanism(loadSubmechanismFile(path).modules.at(0), path);
}

std::vector<Vector3> states(bool tracking) {
  std::vector<Vector3> out;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-0.35, 0.35);
  for (int i = 0; i < 64; ++i) {
    if (tracking) {
      const double t = 1e-3 * i;
      out.emplace_back(0.3 * std::sin(2.0 * t), 0.25 * std::sin(3.0 * t + 1.0), 0.2 * std::sin(1.5 * t + 2.0));
    } else {
      out.emplace_back(u(rng), u(rng), u(rng));
    }
  }
  return out;
}

void closure(benchmark::State& state, const std::string& yml, bool tracking) {
  const SubmechanismPtr m = module(yml);
  ModuleState s = m->createState();
  const std::vector<Vector3> ys = states(tracking);
  const Vector3 yd(0.5, -0.3, 0.2);
  std::size_t i = 0;
  for (auto _ : state) {
    m->closure(ys[i], yd, s);
    benchmark::DoNotOptimize(s.g.data());
    i = (i + 1) % ys.size();
  }
}

void rotativeInverse(benchmark::State& state) {
  const auto m = std::dynamic_pointer_cast<const ActiveAnkleModule>(module("active_ankle.yml"));
  std::vector<Matrix3> Rs;
  for (const Vector3& y : states(false)) {
    AnklePose pose;
    m->platformPose(y, pose);
    Rs.push_back(pose.R);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    Vector3 y = m->rotativeInverse(Rs[i]);
    benchmark::DoNotOptimize(y.data());
    i = (i + 1) % Rs.size();
  }
}

void platformPoses(benchmark::State& state) {
  const auto m = std::dynamic_pointer_cast<const ActiveAnkleModule>(module("active_ankle.yml"));
  const std::vector<Vector3> ys = states(false);
  std::size_t i = 0;
  for (auto _ : state) {
    std::vector<AnklePose> poses = m->platformPoses(ys[i]);
    benchmark::DoNotOptimize(poses.data());
    i = (i + 1) % ys.size();
  }
}

}  // namespace

BENCHMARK_CAPTURE(closure, random_analytical, std::string("active_ankle.yml"), false);
BENCHMARK_CAPTURE(closure, random_numerical, std::string("active_ankle_numerical.yml"), false);
BENCHMARK_CAPTURE(closure, tracking_analytical, std::string("active_ankle.yml"), true);
BENCHMARK_CAPTURE(closure, tracking_numerical, std::string("active_ankle_numerical.yml"), true);
BENCHMARK(rotativeInverse);
BENCHMARK(platformPoses)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
