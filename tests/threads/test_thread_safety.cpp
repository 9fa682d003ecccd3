// One const Model / HybridModel shared by several threads, each with its own Data: results must be
// identical to a single-threaded run (the models are immutable; all state lives in Data). CI also
// runs this test under ThreadSanitizer.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "hybrid_models.hpp"
#include "spindle/algorithms/aba.hpp"
#include "spindle/algorithms/crba.hpp"
#include "spindle/algorithms/rnea.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "test_models.hpp"

using namespace spindle;
using namespace spindle::test;

namespace {
constexpr int kThreads = 4;
constexpr int kStates = 20;
}  // namespace

TEST(ThreadSafety, TreeAlgorithmsShareOneModel) {
  const Model& model = treeModels().back().model;  // full RH5 with free flyer
  std::mt19937 rng(51);
  std::vector<VectorX> q, v, a;
  for (int k = 0; k < kStates; ++k) {
    q.push_back(randomConfiguration(model, rng));
    v.push_back(randomVector(model.nv, rng));
    a.push_back(randomVector(model.nv, rng));
  }
  // Reference, single-threaded.
  std::vector<VectorX> tau_ref, ddq_ref;
  std::vector<MatrixX> M_ref;
  {
    Data d(model);
    for (int k = 0; k < kStates; ++k) {
      tau_ref.push_back(rnea(model, d, q[k], v[k], a[k]));
      M_ref.push_back(crba(model, d, q[k]));
      ddq_ref.push_back(aba(model, d, q[k], v[k], tau_ref[k]));
    }
  }
  std::vector<int> mismatches(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      Data d(model);
      for (int rep = 0; rep < 5; ++rep)
        for (int k = (t + rep) % kStates, n = 0; n < kStates; ++n, k = (k + 1) % kStates) {
          if (rnea(model, d, q[k], v[k], a[k]) != tau_ref[k]) ++mismatches[t];
          if (crba(model, d, q[k]) != M_ref[k]) ++mismatches[t];
          if (aba(model, d, q[k], v[k], tau_ref[k]) != ddq_ref[k]) ++mismatches[t];
        }
    });
  }
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

TEST(ThreadSafety, HybridAlgorithmsShareOneModel) {
  for (const NamedHybrid& nh : hybridModels()) {
    const HybridModel& hm = nh.model;
    std::mt19937 rng(52);
    std::vector<VectorX> y, yd, ydd;
    for (int k = 0; k < kStates; ++k) {
      y.push_back(randomY(hm, rng, nh.scale));
      yd.push_back(randomVector(hm.m, rng));
      ydd.push_back(randomVector(hm.m, rng));
    }
    // Every thread visits the states in the same order from fresh data, so warm starts (and the
    // assembly modes they select) are the same as in the reference run.
    std::vector<VectorX> tau_ref;
    {
      HybridData d(hm);
      for (int k = 0; k < kStates; ++k) {
        inverseDynamics(hm, d, y[k], yd[k], ydd[k]);
        tau_ref.push_back(d.tau_u);
      }
    }
    std::vector<int> mismatches(kThreads, 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
      threads.emplace_back([&, t] {
        HybridData d(hm);
        for (int k = 0; k < kStates; ++k) {
          inverseDynamics(hm, d, y[k], yd[k], ydd[k]);
          if (d.tau_u != tau_ref[k]) ++mismatches[t];
        }
      });
    }
    for (std::thread& th : threads) th.join();
    for (int t = 0; t < kThreads; ++t) EXPECT_EQ(mismatches[t], 0) << nh.name << " thread " << t;
  }
}
