// H_y = GᵀMG as forward dynamics and independentMassMatrix form it (from the composite-inertia
// columns, without M) against the product of the spanning tree's CRBA matrix with the dense G, on
// every hybrid model and every module type; and the bias RNEA of the same pass against rnea().
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "hybrid_models.hpp"
#include "spindle/algorithms/crba.hpp"
#include "spindle/algorithms/rnea.hpp"
#include "spindle/hybrid/algorithms.hpp"
#include "test_models.hpp"

using namespace spindle;
using namespace spindle::test;

namespace {

struct Case {
  std::string name;
  const HybridModel* model;
  double scale;
};

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The RH5 legs with one serial module that hangs from two bodies: (LRHip1, LRHip2, LLHip2) from
// the pelvis and from LLHip1's link; the left leg's lambdas hang from it in turn. No published
// model has such a module (the constraint embedding rejects it), but the submechanism format
// allows it.
HybridModel twoHandledLegs() {
  std::ifstream in(modelPath("spindle/rh5_legs_numerical.yml"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = replaced(ss.str(), R"(- name: two_revolute_joints
  type: RR
  contextual_name: left_hip01_joint
  jointnames_independent: [LLHip1, LLHip2]
  jointnames_spanningtree: [LLHip1, LLHip2]
  jointnames_active: [LLHip1, LLHip2]
)",
                              R"(- name: one_revolute_joint
  type: R
  contextual_name: left_hip1_joint
  jointnames_independent: [LLHip1]
  jointnames_spanningtree: [LLHip1]
  jointnames_active: [LLHip1]

- name: three_revolute_joints
  type: 3R
  contextual_name: both_hips
  jointnames_independent: [LRHip1, LRHip2, LLHip2]
  jointnames_spanningtree: [LRHip1, LRHip2, LLHip2]
  jointnames_active: [LRHip1, LRHip2, LLHip2]
)");
  text = replaced(text, R"(- name: two_revolute_joints
  type: RR
  contextual_name: right_hip01_joint
  jointnames_independent: [LRHip1, LRHip2]
  jointnames_spanningtree: [LRHip1, LRHip2]
  jointnames_active: [LRHip1, LRHip2]
)",
                  "");
  return loadHybridModel(modelPath("arc-opt-wbc/models/rh5/urdf/rh5_legs_hybrid.urdf"),
                         writeTempFile("two_handled_legs.yml", text));
}

const std::vector<Case>& cases() {
  static const std::vector<HybridModel> extra = [] {
    std::vector<HybridModel> m;
    const std::vector<std::pair<std::string, std::string>> files{
        {"spindle/book/ankle_2sprr1u_table_4_1.urdf", "spindle/book/ankle_2sprr1u_table_4_1.yml"},
        {"spindle/book/torso_2spu1u_table_4_4.urdf", "spindle/book/torso_2spu1u_table_4_4.yml"},
        {"spindle/stewart/stewart_6ups.urdf", "spindle/stewart/stewart_6ups.yml"},
        {"spindle/stewart_rus/stewart_6rus.urdf", "spindle/stewart_rus/stewart_6rus.yml"},
        {"spindle/active_ankle/active_ankle.urdf", "spindle/active_ankle/active_ankle.yml"},
        {"spindle/slider_crank/slider_crank_su.urdf", "spindle/slider_crank/slider_crank_su.yml"},
        {"spindle/parallelogram/double_parallelogram.urdf", "spindle/parallelogram/double_parallelogram.yml"},
        {"spindle/rus3/rus3_wrist.urdf", "spindle/rus3/rus3_wrist.yml"},
        {"arc-opt-wbc/models/rh5/urdf/rh5_hybrid.urdf", "arc-opt-wbc/models/rh5/hyrodyn/rh5_hybrid.yml"},
        {"arc-opt-wbc/models/rh5v2/urdf/rh5v2_hybrid.urdf", "arc-opt-wbc/models/rh5v2/hyrodyn/rh5v2_hybrid.yml"},
    };
    for (const auto& [urdf, yml] : files) m.push_back(loadHybridModel(modelPath(urdf), modelPath(yml)));
    m.push_back(twoHandledLegs());
    return m;
  }();
  static const std::vector<Case> all = [] {
    std::vector<Case> c;
    for (const NamedHybrid& nh : hybridModels()) c.push_back({nh.name, &nh.model, nh.scale});
    // Named by the file, except the one written to a temporary file (whose name has the pid).
    for (const HybridModel& hm : extra) {
      const std::string stem = std::filesystem::path(hm.submechanism_file).stem().string();
      const bool temp = stem.find("two_handled_legs") != std::string::npos;
      c.push_back({temp ? "two_handled_legs" : stem, &hm, 0.2});
    }
    return c;
  }();
  return all;
}

// G as one dense n×m matrix from the module blocks.
MatrixX denseG(const HybridModel& hm, const HybridData& hd) {
  MatrixX G = MatrixX::Zero(hm.n(), hm.m);
  for (int i = 0; i < hm.moduleCount(); ++i) {
    const Submechanism& mod = *hm.modules[i];
    G.block(hm.v_offset[i], hm.yd_offset[i], mod.n(), mod.m()) = hd.modules[i].G;
  }
  return G;
}

// Gᵀ M G at hd's closed configuration, from the tree's CRBA and the dense G.
MatrixX crbaHy(const HybridModel& hm, const HybridData& hd, Data& ref) {
  const MatrixX G = denseG(hm, hd);
  return G.transpose() * crba(hm.tree, ref, hd.q) * G;
}

class ProjectedInertia : public ::testing::TestWithParam<int> {
 protected:
  const Case& c() const { return cases()[GetParam()]; }
};

}  // namespace

TEST_P(ProjectedInertia, EqualsGTransposeCrbaG) {
  const HybridModel& hm = *c().model;
  HybridData hd(hm);
  Data ref(hm.tree);
  std::mt19937 rng(41);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX y = randomY(hm, rng, c().scale);
    const MatrixX Hy = independentMassMatrix(hm, hd, y);
    EXPECT_LT(relErr(Hy, crbaHy(hm, hd, ref)), 1e-12) << c().name;
    EXPECT_EQ(relErr(Hy, Hy.transpose()), 0.0) << c().name;
  }
}

TEST_P(ProjectedInertia, ForwardDynamicsFormsTheSameHyAndTheBiasRnea) {
  const HybridModel& hm = *c().model;
  HybridData hd(hm);
  Data ref(hm.tree);
  std::mt19937 rng(42);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX y = randomY(hm, rng, c().scale);
    const VectorX yd = randomVector(hm.m, rng);
    forwardDynamics(hm, hd, y, yd, randomVector(hm.p, rng));
    EXPECT_LT(relErr(hd.Hy, crbaHy(hm, hd, ref)), 1e-12) << c().name;
    // The pass's RNEA ran at q̈ = g (ÿ = 0): q̈ in hd is G ÿ + g afterwards, so rebuild it.
    VectorX qdd = VectorX::Zero(hm.n());
    for (int i = 0; i < hm.moduleCount(); ++i) {
      qdd.segment(hm.v_offset[i], hm.modules[i]->n()) = hd.modules[i].g;
    }
    const VectorX tau = rnea(hm.tree, ref, hd.q, hd.qd, qdd);
    EXPECT_LT(relErr(hd.tree.tau, tau), 1e-12) << c().name;
  }
}

TEST(ProjectedInertia, SomeModelHasAModuleHangingFromTwoBodies) {
  int multi = 0;
  for (const Case& k : cases()) {
    HybridData hd(*k.model);
    for (int i = 0; i < k.model->moduleCount(); ++i) {
      multi += hd.projected.exit_begin[i + 1] - hd.projected.exit_begin[i] > 1 ? 1 : 0;
    }
  }
  EXPECT_GT(multi, 0);
}

INSTANTIATE_TEST_SUITE_P(Models, ProjectedInertia, ::testing::Range(0, static_cast<int>(cases().size())),
                         [](const auto& info) {
                           std::string n = cases()[info.param].name;
                           for (char& ch : n) {
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           }
                           return n;
                         });
