// `spindle state`, `idyn` and `fdyn`: the JSON outputs equal the library's hybrid algorithms, and
// the commands invert each other.

#include <gtest/gtest.h>

#include <random>

#include "cli_hybrid_models.hpp"
#include "cli_runner.hpp"
#include "mini_json.hpp"
#include "spindle/hybrid/algorithms.hpp"

namespace spindle::test {
namespace {

std::vector<double> toStd(const VectorX& x) { return {x.data(), x.data() + x.size()}; }
VectorX toEigen(const std::vector<double>& x) {
  return Eigen::Map<const VectorX>(x.data(), static_cast<Eigen::Index>(x.size()));
}

void expectNear(const std::vector<double>& actual, const VectorX& expected, double tol, const char* what) {
  ASSERT_EQ(actual.size(), static_cast<std::size_t>(expected.size())) << what;
  EXPECT_LE(relErr(toEigen(actual), expected), tol) << what;
}

JsonValue runJson(const std::vector<std::string>& args) {
  const CliResult r = runCli(args);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_EQ(lines(r.out).size(), 1u) << "one JSON object on one line";
  return parseJson(r.out);
}

// A state inside the RH5 leg's workspace, away from the reference.
struct State {
  VectorX y, yd, ydd;
};
State rh5State() {
  std::mt19937 rng(7);
  State s;
  s.y = (VectorX(6) << 0.1, -0.15, 0.05, 0.4, 0.08, -0.12).finished();
  s.yd = randomVector(6, rng);
  s.ydd = randomVector(6, rng);
  return s;
}

TEST(CliHybridIdyn, JsonEqualsTheLibrary) {
  const HybridFiles f = rh5NumericalLeg();
  const HybridModel hm = f.load();
  const State s = rh5State();
  const JsonValue out = runJson(hybridArgs("idyn", f,
                                           {"--y", joinNumbers(toStd(s.y)), "--yd", joinNumbers(toStd(s.yd)), "--ydd",
                                            joinNumbers(toStd(s.ydd)), "--json"}));
  HybridData hd(hm);
  inverseDynamics(hm, hd, s.y, s.yd, s.ydd);
  expectNear(out["tau_u"].numbers(), hd.tau_u, 1e-12, "tau_u");
  expectNear(out["tau_y"].numbers(), hd.tau_y, 1e-12, "tau_y");
  expectNear(out["tau"].numbers(), hd.tau, 1e-12, "tau");
  ASSERT_EQ(out["u_names"].array.size(), hm.u_names.size());
  for (std::size_t k = 0; k < hm.u_names.size(); ++k) EXPECT_EQ(out["u_names"][k].str(), hm.u_names[k]);
}

TEST(CliHybridFdyn, InvertsIdynWithActuatorAndIndependentForces) {
  const HybridFiles f = rh5NumericalLeg();
  const State s = rh5State();
  const std::string y = joinNumbers(toStd(s.y)), yd = joinNumbers(toStd(s.yd));
  const JsonValue id =
      runJson(hybridArgs("idyn", f, {"--y", y, "--yd", yd, "--ydd", joinNumbers(toStd(s.ydd)), "--json"}));
  const JsonValue fd =
      runJson(hybridArgs("fdyn", f, {"--y", y, "--yd", yd, "--tau", joinNumbers(id["tau_u"].numbers()), "--json"}));
  expectNear(fd["ydd"].numbers(), s.ydd, 1e-9, "ydd from tau_u");
  const JsonValue fdy = runJson(hybridArgs(
      "fdyn", f,
      {"--y", y, "--yd", yd, "--tau-y", joinNumbers(id["tau_y"].numbers()), "--method", "direct", "--json"}));
  expectNear(fdy["ydd"].numbers(), s.ydd, 1e-9, "ydd from tau_y");
  EXPECT_EQ(fd["qdd"].array.size(), 18u);
}

TEST(CliHybridState, FromActuatorsInvertsFromIndependentJoints) {
  const HybridFiles f = rh5NumericalLeg();
  const HybridModel hm = f.load();
  const State s = rh5State();
  const JsonValue fwd = runJson(hybridArgs("state", f,
                                           {"--y", joinNumbers(toStd(s.y)), "--yd", joinNumbers(toStd(s.yd)), "--ydd",
                                            joinNumbers(toStd(s.ydd)), "--json"}));
  HybridData hd(hm);
  systemState(hm, hd, s.y, s.yd, s.ydd);
  expectNear(fwd["q"].numbers(), hd.q, 1e-12, "q");
  expectNear(fwd["qd"].numbers(), hd.qd, 1e-12, "qd");
  expectNear(fwd["qdd"].numbers(), hd.qdd, 1e-12, "qdd");
  expectNear(fwd["u"].numbers(), hd.u, 1e-12, "u");
  const JsonValue back =
      runJson(hybridArgs("state", f,
                         {"--u", joinNumbers(fwd["u"].numbers()), "--ud", joinNumbers(fwd["ud"].numbers()), "--udd",
                          joinNumbers(fwd["udd"].numbers()), "--json"}));
  expectNear(back["y"].numbers(), s.y, 1e-9, "y");
  expectNear(back["yd"].numbers(), s.yd, 1e-9, "yd");
  expectNear(back["ydd"].numbers(), s.ydd, 1e-9, "ydd");
  expectNear(back["q"].numbers(), hd.q, 1e-9, "q");
}

TEST(CliHybridState, MissingDerivativesAreZero) {
  const HybridFiles f = rh5NumericalLeg();
  const State s = rh5State();
  const JsonValue out = runJson(hybridArgs("state", f, {"--y", joinNumbers(toStd(s.y)), "--json"}));
  expectNear(out["yd"].numbers(), VectorX::Zero(6), 0.0, "yd");
  expectNear(out["qd"].numbers(), VectorX::Zero(18), 0.0, "qd");
  expectNear(out["udd"].numbers(), VectorX::Zero(6), 0.0, "udd");
}

TEST(CliHybridIdyn, FreeFlyerTakesSevenPositions) {
  const HybridFiles f = hyper2Floating();
  const HybridModel hm = f.load();
  ASSERT_EQ(hm.nqy, 27);
  VectorX y = hm.neutralY();
  y.head(3) << 0.1, -0.2, 0.3;
  y.segment(3, 4) << 0.0, 0.0, std::sin(0.2), std::cos(0.2);  // qx qy qz qw: a turn about z
  std::mt19937 rng(3);
  const VectorX yd = 0.3 * randomVector(hm.m, rng);
  const JsonValue out =
      runJson(hybridArgs("idyn", f, {"--y", joinNumbers(toStd(y)), "--yd", joinNumbers(toStd(yd)), "--json"}));
  HybridData hd(hm);
  inverseDynamics(hm, hd, y, yd, VectorX::Zero(hm.m));
  expectNear(out["tau_y"].numbers(), hd.tau_y, 1e-12, "tau_y");
  expectNear(out["tau_u"].numbers(), hd.tau_u, 1e-12, "tau_u");
}

TEST(CliHybridText, TablesNameTheJoints) {
  const HybridFiles f = rh5NumericalLeg();
  const CliResult r = runCli(hybridArgs("idyn", f, {"--y", "0,0,0,0.3,0,0"}));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* s : {"tau_u", "tau_y", "LLKnee_Act1", "LLAnkle_B22", "actuated joints"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

}  // namespace
}  // namespace spindle::test
