// Forward dynamics of a chain of k RH5-knee lambda modules (n = 3k, m = k), k = 1 … 128: the
// direct method (GᵀMG, O(n³)) against constraint embedding (O(n)) and the implicit cut-joint
// constraints (KKT). One line per method in kMethods.
// scripts/plot_fd_chain.py plots the JSON output (--benchmark_format=json).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <random>
#include <string>

#include "hybrid_models.hpp"
#include "module_chains.hpp"
#include "spindle/hybrid/constraint_embedding.hpp"
#include "spindle/hybrid/hybrid_data.hpp"
#include "spindle/hybrid/implicit_dynamics.hpp"

namespace {

using namespace spindle;

using ForwardDynamics = void (*)(const HybridModel&, HybridData&, ConstVectorRef, ConstVectorRef, ConstVectorRef,
                                 const ExternalForces*);

struct Method {
  const char* name;
  ForwardDynamics fd;
};

const Method kMethods[] = {
    {"direct", &forwardDynamics},
    {"embedding", &forwardDynamicsEmbedding},
    {"implicit", &forwardDynamicsImplicit},
};

constexpr int kMaxChain = 128;

const HybridModel& chain(int k) {
  static std::map<int, std::unique_ptr<HybridModel>> models;
  auto& slot = models[k];
  if (!slot)
    slot = std::make_unique<HybridModel>(test::loadGenerated(test::lambdaChain(k), "bench_chain_" + std::to_string(k)));
  return *slot;
}

void runForwardDynamics(benchmark::State& state, ForwardDynamics fd) {
  const HybridModel& hm = chain(static_cast<int>(state.range(0)));
  HybridData hd(hm);
  std::mt19937 rng(1);
  const VectorX y = test::randomY(hm, rng, 0.5);
  const VectorX yd = VectorX::Constant(hm.m, 0.5);
  const VectorX tau_u = VectorX::Constant(hm.p, 20.0);
  // One call outside the timing: the implicit method builds its cut-joint workspace on first use,
  // which is set-up cost, not the cost per call.
  fd(hm, hd, y, yd, tau_u, nullptr);
  for (auto _ : state) {
    fd(hm, hd, y, yd, tau_u, nullptr);
    benchmark::DoNotOptimize(hd.ydd.data());
    benchmark::ClobberMemory();
  }
  state.counters["n"] = hm.n();
  state.counters["m"] = hm.m;
}

const bool kRegistered = [] {
  for (const Method& method : kMethods) {
    auto* b =
        benchmark::RegisterBenchmark((std::string("fd_chain/") + method.name).c_str(), runForwardDynamics, method.fd);
    b->RangeMultiplier(2)->Range(1, kMaxChain)->Unit(benchmark::kNanosecond);
    // Between the powers of two, where the direct and embedding methods cross over.
    b->Arg(24)->Arg(40)->Arg(48);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
