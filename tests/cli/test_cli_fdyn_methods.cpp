// `spindle fdyn --method auto|direct|embedding|implicit`: every method gives the library's direct
// result, the JSON says which method ran (auto resolved for the model), and the text output too.

#include <gtest/gtest.h>

#include <random>

#include "cli_hybrid_models.hpp"
#include "cli_runner.hpp"
#include "mini_json.hpp"
#include "spindle/hybrid/forward_dynamics.hpp"

namespace spindle::test {
namespace {

std::vector<double> toStd(const VectorX& x) { return {x.data(), x.data() + x.size()}; }
VectorX toEigen(const std::vector<double>& x) {
  return Eigen::Map<const VectorX>(x.data(), static_cast<Eigen::Index>(x.size()));
}

JsonValue runJson(const std::vector<std::string>& args) {
  const CliResult r = runCli(args);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return parseJson(r.out);
}

TEST(CliFdynMethods, EveryMethodGivesTheDirectResult) {
  const HybridFiles f = rh5NumericalLeg();
  const HybridModel hm = f.load();
  std::mt19937 rng(11);
  const VectorX y = (VectorX(6) << 0.1, -0.15, 0.05, 0.4, 0.08, -0.12).finished();
  const VectorX yd = randomVector(6, rng), tau = 5.0 * randomVector(6, rng);
  HybridData hd(hm);
  forwardDynamics(hm, hd, y, yd, tau);
  for (const std::string method : {"direct", "embedding", "implicit"}) {
    for (const char* force : {"--tau", "--tau-y"}) {
      const VectorX& input = std::string(force) == "--tau" ? tau : hd.tau_y;
      const JsonValue out = runJson(hybridArgs("fdyn", f,
                                               {"--y", joinNumbers(toStd(y)), "--yd", joinNumbers(toStd(yd)), force,
                                                joinNumbers(toStd(input)), "--method", method, "--json"}));
      EXPECT_EQ(out["method"].str(), method);
      EXPECT_LE(relErr(toEigen(out["ydd"].numbers()), hd.ydd), 1e-9) << method << " " << force;
      EXPECT_LE(relErr(toEigen(out["qdd"].numbers()), hd.qdd), 1e-9) << method << " " << force;
      EXPECT_LE(relErr(toEigen(out["udd"].numbers()), hd.udd), 1e-9) << method << " " << force;
    }
  }
}

TEST(CliFdynMethods, AutoStatesTheMethodItChose) {
  const HybridFiles f = rh5NumericalLeg();
  const std::vector<std::string> state{"--y", "0,0,0.1,0.2,0,0", "--tau", "1,2,3,4,5,6"};
  std::vector<std::string> args = hybridArgs("fdyn", f, state);
  args.push_back("--json");
  const std::string expected = forwardDynamicsMethodName(automaticForwardDynamicsMethod(f.load()));
  EXPECT_NE(expected, "auto");
  EXPECT_EQ(runJson(args)["method"].str(), expected);  // auto is the default
  args.insert(args.end(), {"--method", "auto"});
  EXPECT_EQ(runJson(args)["method"].str(), expected);
  const CliResult text =
      runCli(hybridArgs("fdyn", f, {"--y", "0,0,0.1,0.2,0,0", "--tau", "1,2,3,4,5,6", "--method", "implicit"}));
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("method: implicit"), std::string::npos) << text.out;
}

}  // namespace
}  // namespace spindle::test
