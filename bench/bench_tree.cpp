// Timing of the tree algorithms on the published models: forward kinematics (q and q, v, a),
// RNEA, CRBA, ABA and one end-effector frame Jacobian.
//
//   build/bench/bench/bench_tree [--benchmark_filter=RNEA] [--benchmark_repetitions=5]
//
// Every benchmark works on one random but fixed state (seeded generator), so runs are comparable.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "spindle/algorithms/aba.hpp"
#include "spindle/algorithms/crba.hpp"
#include "spindle/algorithms/jacobian.hpp"
#include "spindle/algorithms/kinematics.hpp"
#include "spindle/algorithms/mass_matrix_and_rnea.hpp"
#include "spindle/algorithms/rnea.hpp"
#include "spindle/io/urdf.hpp"

namespace {

using namespace spindle;

/// A model with its workspace and a fixed random state.
struct Case {
  std::string name;
  Model model;
  std::unique_ptr<Data> data;
  VectorX q, v, a, tau;
  int frame = 0;  ///< the end-effector frame of the Jacobian benchmark
};

VectorX randomVector(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  VectorX x(n);
  for (int i = 0; i < n; ++i) x[i] = d(rng);
  return x;
}

std::unique_ptr<Case> makeCase(const std::string& name, Model model, const std::string& end_effector) {
  auto c = std::make_unique<Case>();
  c->name = name;
  c->model = std::move(model);
  c->data = std::make_unique<Data>(c->model);
  std::mt19937 rng(20240611u);
  c->q = randomConfiguration(c->model, rng);
  c->v = randomVector(c->model.nv, rng);
  c->a = randomVector(c->model.nv, rng);
  c->tau = randomVector(c->model.nv, rng);
  c->frame = c->model.frameIndex(end_effector);
  return c;
}

std::string modelPath(const std::string& relative) { return std::string(SPINDLE_MODELS_DIR) + "/" + relative; }

std::vector<std::unique_ptr<Case>>& cases() {
  static std::vector<std::unique_ptr<Case>> all;
  return all;
}

void loadCases() {
  const std::string base = "arc-opt-wbc/models/";
  cases().push_back(makeCase("kuka_iiwa", loadUrdf(modelPath(base + "kuka/urdf/kuka_iiwa.urdf")), "kuka_lbr_l_tcp"));
  cases().push_back(
      makeCase("rh5_leg", loadUrdf(modelPath(base + "rh5/urdf/rh5_single_leg_hybrid.urdf")), "LLAnkle_FT"));
  UrdfOptions fb;
  fb.floating_base = true;
  Model full = loadUrdf(modelPath(base + "rh5/urdf/rh5_hybrid.urdf"), fb);
  // The head actuators are massless in the published tree; a small rotor inertia keeps ABA regular.
  for (const char* j : {"Head_Act1", "Head_Act2", "Head_Act3"}) full.armature[full.idx_v[full.jointIndex(j)]] = 1e-4;
  cases().push_back(makeCase("rh5_full_ff", std::move(full), "ARWrist_FT"));
  // The serial RH5 (parallel modules replaced by their independent joints): 32 joints + free flyer,
  // the size of the 34-DOF humanoids the published RBDL/Pinocchio timings use.
  cases().push_back(makeCase("rh5_serial_ff", loadUrdf(modelPath(base + "rh5/urdf/rh5.urdf"), fb), "ARWrist_FT"));
}

void BM_FK_q(benchmark::State& state, Case* c) {
  for (auto _ : state) {
    forwardKinematics(c->model, *c->data, c->q);
    benchmark::DoNotOptimize(c->data->oMi.back());
    benchmark::ClobberMemory();
  }
}

void BM_FK_qva(benchmark::State& state, Case* c) {
  for (auto _ : state) {
    forwardKinematics(c->model, *c->data, c->q, c->v, c->a);
    benchmark::DoNotOptimize(c->data->a.back());
    benchmark::ClobberMemory();
  }
}

void BM_RNEA(benchmark::State& state, Case* c) {
  for (auto _ : state) {
    const VectorX& tau = rnea(c->model, *c->data, c->q, c->v, c->a);
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
  }
}

void BM_CRBA(benchmark::State& state, Case* c) {
  for (auto _ : state) {
    const MatrixX& M = crba(c->model, *c->data, c->q);
    benchmark::DoNotOptimize(M.data());
    benchmark::ClobberMemory();
  }
}

// M and τ from one set of placements, against BM_CRBA + BM_RNEA.
void BM_CRBA_RNEA(benchmark::State& state, Case* c) {
  for (auto _ : state) {
    massMatrixAndRnea(c->model, *c->data, c->q, c->v, c->a);
    benchmark::DoNotOptimize(c->data->M.data());
    benchmark::DoNotOptimize(c->data->tau.data());
    benchmark::ClobberMemory();
  }
}

void BM_ABA(benchmark::State& state, Case* c) {
  for (auto _ : state) {
    const VectorX& ddq = aba(c->model, *c->data, c->q, c->v, c->tau);
    benchmark::DoNotOptimize(ddq.data());
    benchmark::ClobberMemory();
  }
}

/// frameJacobian alone (placements computed once before the loop), world-aligned.
void BM_Jacobian(benchmark::State& state, Case* c) {
  forwardKinematics(c->model, *c->data, c->q);
  Matrix6X& J = c->data->J;
  for (auto _ : state) {
    frameJacobian(c->model, *c->data, c->frame, ReferenceFrame::WorldAligned, J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
}

/// forwardKinematics(q) followed by frameJacobian: what a controller pays for a fresh Jacobian.
void BM_FK_Jacobian(benchmark::State& state, Case* c) {
  Matrix6X& J = c->data->J;
  for (auto _ : state) {
    forwardKinematics(c->model, *c->data, c->q);
    frameJacobian(c->model, *c->data, c->frame, ReferenceFrame::WorldAligned, J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
}

}  // namespace

int main(int argc, char** argv) {
  loadCases();
  using Fn = void (*)(benchmark::State&, Case*);
  const std::pair<const char*, Fn> benches[] = {
      {"BM_FK_q", BM_FK_q},         {"BM_FK_qva", BM_FK_qva},           {"BM_RNEA", BM_RNEA},
      {"BM_CRBA", BM_CRBA},         {"BM_CRBA_RNEA", BM_CRBA_RNEA},     {"BM_ABA", BM_ABA},
      {"BM_Jacobian", BM_Jacobian}, {"BM_FK_Jacobian", BM_FK_Jacobian},
  };
  for (const auto& [bname, fn] : benches)
    for (const auto& c : cases())
      benchmark::RegisterBenchmark((std::string(bname) + "/" + c->name).c_str(), fn, c.get());
  for (const auto& c : cases())
    std::printf("%s: nq=%d nv=%d bodies=%d frames=%zu jacobian frame '%s' (%zu supporting joints)\n", c->name.c_str(),
                c->model.nq, c->model.nv, c->model.nbodies, c->model.frames.size(),
                c->model.frames[c->frame].name.c_str(), c->model.support[c->model.frames[c->frame].body].size());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
