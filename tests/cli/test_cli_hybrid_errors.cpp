// Bad input to the hybrid commands: exit status 2 and exactly one line "spindle: error: ..." on
// stderr, nothing on stdout.

#include <gtest/gtest.h>

#include <fstream>

#include "cli_hybrid_models.hpp"
#include "cli_runner.hpp"
#include "test_models.hpp"

namespace spindle::test {
namespace {

void expectError(const std::vector<std::string>& args, const std::vector<std::string>& mentions) {
  std::string cmd;
  for (const auto& a : args) cmd += " " + a;
  SCOPED_TRACE("spindle" + cmd);
  const CliResult r = runCli(args);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  const auto err = lines(r.err);
  ASSERT_EQ(err.size(), 1u) << r.err;
  EXPECT_EQ(err[0].rfind("spindle: error: ", 0), 0u) << err[0];
  for (const std::string& m : mentions) EXPECT_NE(err[0].find(m), std::string::npos) << "'" << m << "' in: " << err[0];
}

const std::string kY6 = "0,0,0,0,0,0";

TEST(CliHybridErrors, WrongLengthNamesTheOptionAndTheCount) {
  const HybridFiles f = rh5NumericalLeg();
  expectError(hybridArgs("idyn", f, {"--y", "1,2,3"}), {"--y: expected 6 values", "nqy = 6", "got 3"});
  expectError(hybridArgs("idyn", f, {"--y", kY6, "--ydd", "1"}), {"--ydd: expected 6 values", "m = 6", "got 1"});
  expectError(hybridArgs("state", f, {"--u", "1,2"}), {"--u: expected 6 values", "p = 6", "got 2"});
  expectError(hybridArgs("fdyn", f, {"--y", kY6, "--tau", "1"}), {"--tau: expected 6 values", "p = 6"});
  expectError(hybridArgs("fdyn", f, {"--y", kY6, "--tau-y", "1,2"}), {"--tau-y: expected 6 values", "m = 6"});
  expectError(hybridArgs("idyn", hyper2Floating(), {"--y", kY6}),
              {"--y: expected 27 values", "free flyer contributes 7: x y z qx qy qz qw", "got 6"});
}

TEST(CliHybridErrors, NonUnitFreeFlyerQuaternion) {
  std::string y = "0,0,0,0,0,0,2";  // qw = 2
  for (int k = 0; k < 20; ++k) y += ",0";
  expectError(hybridArgs("idyn", hyper2Floating(), {"--y", y}), {"--y", "quaternion", "norm 2"});
}

TEST(CliHybridErrors, BrokenYamlIsOneLine) {
  const std::string yml = spindle::test::tempPath("spindle_cli_broken_info.yml");
  std::ofstream(yml) << "submechanisms:\n- name: [unclosed\n  type: {\n";
  expectError({"info", rh5NumericalLeg().urdf, yml}, {"spindle_cli_broken_info.yml"});
  expectError({"idyn", rh5NumericalLeg().urdf, yml, "--y", kY6}, {"spindle_cli_broken_info.yml"});
}

TEST(CliHybridErrors, OutsideTheWorkspaceNamesTheModule) {
  std::vector<double> values(20, 0.0);
  values[3] = 10.0;  // the left knee, far outside its range
  const std::string y = joinNumbers(values);
  expectError(hybridArgs("idyn", hyper2(), {"--y", y}), {"module 'left_knee_joint"});
  expectError(hybridArgs("state", hyper2(), {"--y", y}), {"module 'left_knee_joint"});
}

TEST(CliHybridErrors, InputsThatDoNotGoTogether) {
  const HybridFiles f = rh5NumericalLeg();
  expectError(hybridArgs("state", f), {"missing --y or --u"});
  expectError(hybridArgs("state", f, {"--y", kY6, "--u", kY6}), {"--y", "--u"});
  expectError(hybridArgs("state", f, {"--u", kY6, "--yd", kY6}), {"--yd", "--u"});
  expectError(hybridArgs("fdyn", f, {"--y", kY6}), {"missing --tau or --tau-y"});
  expectError(hybridArgs("fdyn", f, {"--y", kY6, "--tau", kY6, "--tau-y", kY6}), {"--tau", "--tau-y"});
  expectError(hybridArgs("idyn", f, {"--ydd", kY6}), {"missing --y"});
}

TEST(CliHybridErrors, UnknownForwardDynamicsMethod) {
  expectError(hybridArgs("fdyn", rh5NumericalLeg(), {"--y", kY6, "--tau", kY6, "--method", "aba"}),
              {"method 'aba' is not available (available: auto, direct, embedding, implicit)"});
}

TEST(CliHybridErrors, ModelFormsThatDoNotFit) {
  const HybridFiles f = rh5NumericalLeg();
  expectError({"idyn", f.urdf, "--y", kY6}, {"needs a hybrid model"});
  expectError({"info", f.yml, f.urdf}, {"URDF first"});
  expectError({"info", f.urdf, f.yml, "--floating-base"}, {"--floating-base", "3T+3R"});
  expectError({"dynamics", f.urdf, f.yml, "--q", kY6}, {f.yml});
  const std::string missing = spindle::test::tempPath("no_such_submechanisms.yml");
  expectError({"info", f.urdf, missing}, {"no_such_submechanisms.yml"});
}

TEST(CliHybridHelp, SubcommandsAreListedAndCsvIsDocumented) {
  const CliResult help = runCli({"--help"});
  EXPECT_EQ(help.status, 0);
  for (const char* cmd : {"state", "idyn", "fdyn"}) EXPECT_NE(help.out.find(cmd), std::string::npos) << cmd;
  const CliResult sub = runCli({"fdyn", "--help"});
  EXPECT_EQ(sub.status, 0);
  for (const char* s : {"--tau-y", "--method", "--csv", "tau_u_<name> (--tau)"})
    EXPECT_NE(sub.out.find(s), std::string::npos) << s;
}

}  // namespace
}  // namespace spindle::test
