// `spindle dynamics`: the JSON output equals the library's results for the same state.

#include <gtest/gtest.h>

#include <random>

#include "cli_models.hpp"
#include "cli_runner.hpp"
#include "mini_json.hpp"
#include "spindle/algorithms/crba.hpp"
#include "spindle/algorithms/rnea.hpp"

namespace spindle::test {
namespace {

std::vector<double> toStd(const VectorX& x) { return {x.data(), x.data() + x.size()}; }

void expectNear(const std::vector<double>& actual, const VectorX& expected, const char* what) {
  ASSERT_EQ(actual.size(), static_cast<std::size_t>(expected.size())) << what;
  const VectorX a = Eigen::Map<const VectorX>(actual.data(), expected.size());
  EXPECT_LT(relErr(a, expected), 1e-12) << what;
}

struct Case {
  std::string path;
  bool floating_base;
};

class CliDynamics : public ::testing::TestWithParam<Case> {};

TEST_P(CliDynamics, JsonEqualsLibrary) {
  UrdfOptions options;
  options.floating_base = GetParam().floating_base;
  const Model m = loadUrdf(GetParam().path, options);
  std::mt19937 rng(42);
  const VectorX q = randomConfiguration(m, rng);
  const VectorX v = randomVector(m.nv, rng);
  const VectorX a = randomVector(m.nv, rng);

  std::vector<std::string> args{"dynamics", GetParam().path,       "--q", joinNumbers(toStd(q)),
                                "--v",      joinNumbers(toStd(v)), "--a", joinNumbers(toStd(a)),
                                "--json"};
  if (GetParam().floating_base) args.push_back("--floating-base");
  const CliResult r = runCli(args);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  ASSERT_EQ(lines(r.out).size(), 1u) << "expected one JSON object on one line";
  const JsonValue out = parseJson(r.out);
  ASSERT_EQ(out.kind, JsonValue::Kind::Object);

  Data data(m);
  expectNear(out["tau"].numbers(), rnea(m, data, q, v, a), "tau");
  expectNear(out["bias"].numbers(), nonLinearEffects(m, data, q, v), "bias");
  expectNear(out["gravity"].numbers(), generalizedGravity(m, data, q), "gravity");
  const MatrixX& M = crba(m, data, q);
  ASSERT_EQ(out["M"].array.size(), static_cast<std::size_t>(m.nv));
  for (int i = 0; i < m.nv; ++i)
    expectNear(out["M"][static_cast<std::size_t>(i)].numbers(), M.row(i).transpose(), "M row");

  const std::vector<std::string> names = m.velocityNames();
  ASSERT_EQ(out["joints"].array.size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k) EXPECT_EQ(out["joints"][k].str(), names[k]);
}

INSTANTIATE_TEST_SUITE_P(Models, CliDynamics,
                         ::testing::Values(Case{kukaUrdf(), false}, Case{rh5LegUrdf(), false}, Case{kukaUrdf(), true}),
                         [](const auto& info) {
                           return std::string(info.index == 0 ? "kuka" : info.index == 1 ? "rh5_leg" : "kuka_ff");
                         });

TEST(CliDynamicsDefaults, MissingVelocityAndAccelerationAreZero) {
  const Model m = loadUrdf(kukaUrdf());
  const std::vector<double> q{0.1, -0.2, 0.3, -0.4, 0.5, -0.6, 0.7};
  // Space-separated, as pasted from elsewhere.
  const CliResult r = runCli({"dynamics", kukaUrdf(), "--q", "0.1 -0.2 0.3 -0.4 0.5 -0.6 0.7", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const JsonValue out = parseJson(r.out);
  Data data(m);
  const VectorX qv = Eigen::Map<const VectorX>(q.data(), 7);
  const VectorX g = generalizedGravity(m, data, qv);
  expectNear(out["tau"].numbers(), g, "tau = g at rest");
  expectNear(out["bias"].numbers(), g, "bias = g at rest");
}

TEST(CliDynamicsText, PrintsATablePerJoint) {
  const CliResult r = runCli({"dynamics", kukaUrdf(), "--q", "0,0,0,0,0,0,0"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("tau"), std::string::npos);
  EXPECT_NE(r.out.find("gravity"), std::string::npos);
  for (int k = 1; k <= 7; ++k) EXPECT_NE(r.out.find("kuka_lbr_l_joint_" + std::to_string(k)), std::string::npos);
}

}  // namespace
}  // namespace spindle::test
