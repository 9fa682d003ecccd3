// Constraint-embedding forward dynamics (book §8.4) against the direct method (eq. 7.36) on every
// hybrid test model, the full RH5 and generated module trees; the factorised inverse of H_y and H_u
// (eq. 8.26) against the assembled matrices; a massless module is reported by name.
#include <gtest/gtest.h>

#include <deque>
#include <iostream>
#include <random>

#include "hybrid_models.hpp"
#include "module_chains.hpp"
#include "spindle/error.hpp"
#include "spindle/hybrid/constraint_embedding.hpp"
#include "spindle/hybrid/hybrid_data.hpp"
#include "test_models.hpp"

using namespace spindle;
using namespace spindle::test;

namespace {

constexpr double kTol = 1e-9;

ExternalForces randomWrenches(const HybridModel& hm, std::mt19937& rng) {
  ExternalForces f(hm.tree.nbodies, Force::Zero());
  for (int b = 1; b < hm.tree.nbodies; ++b) f[b] = Force(Vector6(20.0 * randomVector(6, rng)));
  return f;
}

// Generated models live as long as the test binary: randomY caches reachable ranges by address.
const HybridModel& keep(HybridModel hm) {
  static std::deque<HybridModel> store;
  store.push_back(std::move(hm));
  return store.back();
}

const HybridModel& fullRh5() {
  static const HybridModel& hm = keep(loadHybridModel(modelPath("arc-opt-wbc/models/rh5/urdf/rh5_hybrid.urdf"),
                                                      modelPath("arc-opt-wbc/models/rh5/hyrodyn/rh5_hybrid.yml")));
  return hm;
}

// Largest relative deviation of ÿ, q̈, ü from the direct method over `trials` random states,
// torques and (every other trial) external wrenches, through both entry points (τ_u and τ_y).
double maxDeviation(const HybridModel& hm, double scale, int trials, unsigned seed) {
  std::mt19937 rng(seed);
  HybridData direct(hm), embed(hm);
  double worst = 0.0;
  for (int t = 0; t < trials; ++t) {
    const VectorX y = randomY(hm, rng, scale);
    const VectorX yd = randomVector(hm.m, rng);
    const VectorX tau_u = 10.0 * randomVector(hm.p, rng);
    const VectorX tau_y = 10.0 * randomVector(hm.m, rng);
    const ExternalForces f = randomWrenches(hm, rng);
    const ExternalForces* f_ext = t % 2 ? &f : nullptr;

    forwardDynamics(hm, direct, y, yd, tau_u, f_ext);
    forwardDynamicsEmbedding(hm, embed, y, yd, tau_u, f_ext);
    EXPECT_TRUE(embed.ydd.allFinite());
    worst = std::max({worst, relErr(embed.ydd, direct.ydd), relErr(embed.qdd, direct.qdd),
                      relErr(embed.udd, direct.udd), relErr(embed.tau_y, direct.tau_y)});

    forwardDynamicsIndependent(hm, direct, y, yd, tau_y, f_ext);
    forwardDynamicsEmbeddingIndependent(hm, embed, y, yd, tau_y, f_ext);
    EXPECT_TRUE(embed.ydd.allFinite());
    worst =
        std::max({worst, relErr(embed.ydd, direct.ydd), relErr(embed.qdd, direct.qdd), relErr(embed.udd, direct.udd)});
  }
  return worst;
}

void expectAgrees(const std::string& name, const HybridModel& hm, double scale = 0.5, int trials = 8) {
  const double err = maxDeviation(hm, scale, trials, 7);
  std::cout << "[ embedding ] " << name << " (n " << hm.n() << ", m " << hm.m << "): max rel. deviation " << err
            << "\n";
  EXPECT_LE(err, kTol) << name;
}

// ‖Z H − I‖∞ for Z = [op(e_1) … op(e_m)].
template <typename Op>
double inverseDefect(const HybridModel& hm, HybridData& hd, const MatrixX& H, Op op) {
  MatrixX Z(hm.m, hm.m);
  VectorX e = VectorX::Zero(hm.m), col(hm.m);
  for (int j = 0; j < hm.m; ++j) {
    e.setZero();
    e[j] = 1.0;
    op(hd, e, col);
    Z.col(j) = col;
  }
  return (Z * H - MatrixX::Identity(hm.m, hm.m)).cwiseAbs().maxCoeff();
}

void expectInverses(const std::string& name, const HybridModel& hm, double scale, bool actuation) {
  std::mt19937 rng(11);
  HybridData hd(hm), ref(hm);
  for (int t = 0; t < 3; ++t) {
    const VectorX y = randomY(hm, rng, scale);
    const MatrixX Hy = independentMassMatrix(hm, ref, y);
    const double dy = inverseDefect(hm, hd, Hy, [&](HybridData& d, const VectorX& v, VectorX& out) {
      applyInverseIndependentMassMatrix(hm, d, y, v, out);
    });
    EXPECT_LE(dy, 1e-10) << name << ": H_y";
    if (!actuation) continue;
    const MatrixX Hu = actuationMassMatrix(hm, ref, y);
    const double du = inverseDefect(hm, hd, Hu, [&](HybridData& d, const VectorX& v, VectorX& out) {
      applyInverseActuationMassMatrix(hm, d, y, v, out);
    });
    EXPECT_LE(du, 1e-10) << name << ": H_u";
    if (t == 0) std::cout << "[ inverse   ] " << name << ": |Z H_y - I| " << dy << ", |Z H_u - I| " << du << "\n";
  }
}

bool redundant(const HybridModel& hm) {
  for (const SubmechanismPtr& mod : hm.modules)
    if (mod->p() != 0 && mod->p() != mod->m()) return true;
  return false;
}

}  // namespace

TEST(ConstraintEmbedding, MatchesDirectMethodOnHybridModels) {
  for (const NamedHybrid& nh : hybridModels()) expectAgrees(nh.name, nh.model, nh.scale);
}

TEST(ConstraintEmbedding, MatchesDirectMethodOnFullRh5) { expectAgrees("rh5_full", fullRh5(), 0.3, 4); }

TEST(ConstraintEmbedding, MatchesDirectMethodOnLambdaChains) {
  for (int k : {1, 2, 5, 16, 64}) {
    const std::string name = "lambda_chain_" + std::to_string(k);
    expectAgrees(name, keep(loadGenerated(lambdaChain(k), name)));
  }
}

TEST(ConstraintEmbedding, MatchesDirectMethodOnBookExample3RLambdaR) {
  expectAgrees("3R_lambda_R", keep(loadGenerated(threeRLambdaR(), "3r_lambda_r")));
}

TEST(ConstraintEmbedding, MatchesDirectMethodOnRandomModuleTrees) {
  std::mt19937 rng(2026);
  // The trees must exercise what makes embedding harder than a chain: a parallel module carrying
  // children on its inner bodies (passive link, piston), and a module with several children.
  bool inner_child = false, several_children = false, numerical = false;
  for (int s = 0; s < 8; ++s) {
    const bool floating = s % 2 == 1;
    const std::string name = "module_tree_" + std::to_string(s) + (floating ? "_floating" : "");
    const GeneratedRobot robot = randomModuleTree(rng, 4 + 2 * s, floating);
    std::vector<int> children(robot.modules.size(), 0);
    for (const GeneratedModule& m : robot.modules) {
      numerical = numerical || m.kind == ModuleKind::LambdaNumerical;
      if (m.parent < 0) continue;
      const ModuleKind pk = robot.modules[m.parent].kind;
      inner_child = inner_child || ((pk == ModuleKind::Lambda || pk == ModuleKind::LambdaNumerical) && m.attach != 0);
      several_children = several_children || ++children[m.parent] > 1;
    }
    expectAgrees(name, keep(loadGenerated(robot, name)));
  }
  EXPECT_TRUE(inner_child && several_children && numerical);
}

TEST(ConstraintEmbedding, FactorizedInverseMassMatrices) {
  for (const NamedHybrid& nh : hybridModels()) expectInverses(nh.name, nh.model, nh.scale, !redundant(nh.model));
  expectInverses("rh5_full", fullRh5(), 0.3, !redundant(fullRh5()));
  expectInverses("lambda_chain_5", keep(loadGenerated(lambdaChain(5), "inv_chain")), 0.5, true);
  std::mt19937 rng(5);
  expectInverses("module_tree_floating", keep(loadGenerated(randomModuleTree(rng, 8, true), "inv_tree")), 0.5, true);
}

TEST(ConstraintEmbedding, MasslessModuleIsReportedByName) {
  GeneratedRobot robot = lambdaChain(3);
  robot.modules[2].massless = true;
  const HybridModel& hm = keep(loadGenerated(robot, "massless_lambda"));
  HybridData hd(hm);
  const VectorX zero = VectorX::Zero(hm.m);
  try {
    forwardDynamicsEmbeddingIndependent(hm, hd, hm.neutralY(), zero, zero);
    FAIL() << "a massless lambda must make the embedding singular";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("M2_lambda"), std::string::npos) << e.what();
  }
}

TEST(ConstraintEmbedding, RejectsWrongSizes) {
  const HybridModel& hm = hybridModels().front().model;
  HybridData hd(hm);
  const VectorX yd = VectorX::Zero(hm.m);
  EXPECT_THROW(forwardDynamicsEmbedding(hm, hd, hm.neutralY(), yd, VectorX::Zero(hm.p + 1)), Error);
  EXPECT_THROW(forwardDynamicsEmbeddingIndependent(hm, hd, hm.neutralY(), yd, VectorX::Zero(hm.m + 1)), Error);
}
