// Bad input: exit status 2 and exactly one line "spindle: error: ..." on stderr, nothing on stdout.

#include <gtest/gtest.h>

#include "cli_models.hpp"
#include "cli_runner.hpp"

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

const std::string kQ7 = "0,0,0,0,0,0,0";

TEST(CliErrors, MissingModelFile) {
  const std::string missing = ::testing::TempDir() + "no_such_robot.urdf";
  for (const char* cmd : {"info", "check"}) expectError({cmd, missing}, {"no_such_robot.urdf"});
  expectError({"dynamics", missing, "--q", "0"}, {"no_such_robot.urdf"});
}

TEST(CliErrors, MalformedVector) {
  expectError({"dynamics", kukaUrdf(), "--q", "0,0,zero,0,0,0,0"}, {"--q", "'zero'", "not a number"});
  expectError({"dynamics", kukaUrdf(), "--q", "0,0,,0,0,0,0"}, {"--q", "empty"});
  expectError({"dynamics", kukaUrdf(), "--q", kQ7, "--v", "1,2,3,4,5,6,7,"}, {"--v", "trailing comma"});
}

TEST(CliErrors, WrongLength) {
  expectError({"dynamics", kukaUrdf(), "--q", "1,2,3"},
              {"--q: expected 7 values (model 'kuka_iiwa' has nq = 7), got 3"});
  expectError({"dynamics", rh5LegUrdf(), "--q", "1,2,3"}, {"--q: expected 18 values (model 'RH5' has nq = 18), got 3"});
  expectError({"dynamics", kukaUrdf(), "--q", kQ7, "--a", "1"}, {"--a", "nv = 7", "got 1"});
  expectError({"dynamics", kukaUrdf(), "--floating-base", "--q", kQ7}, {"--q", "nq = 14", "got 7"});
}

TEST(CliErrors, NonFiniteValues) {
  expectError({"dynamics", kukaUrdf(), "--q", "0,0,0,NaN,0,0,0"}, {"--q", "value 4", "not finite"});
  expectError({"dynamics", kukaUrdf(), "--q", kQ7, "--v", "0,0,0,0,0,0,inf"}, {"--v", "value 7", "not finite"});
  expectError({"dynamics", kukaUrdf(), "--q", kQ7, "--a", "1e400,0,0,0,0,0,0"}, {"--a", "out of the range"});
}

TEST(CliErrors, NonUnitQuaternion) {
  expectError({"dynamics", kukaUrdf(), "--floating-base", "--q", "0,0,0,0,0,0,2," + kQ7}, {"--q", "quaternion"});
}

TEST(CliErrors, BadCommandLine) {
  expectError({}, {"subcommand"});
  expectError({"dynamcis", kukaUrdf()}, {"unknown subcommand 'dynamcis'"});
  expectError({"info", kukaUrdf(), "--bogus"}, {"--bogus"});
  expectError({"dynamics", kukaUrdf()}, {"--q"});
  expectError({"info"}, {"MODEL"});
}

TEST(CliErrors, ModelPathIsADirectory) {
  const std::string path = modelPath("arc-opt-wbc/models/kuka/urdf");  // a directory
  expectError({"info", path}, {"directory"});
}

TEST(CliHelp, HelpAndVersionExitZero) {
  const CliResult help = runCli({"--help"});
  EXPECT_EQ(help.status, 0);
  for (const char* cmd : {"info", "dynamics", "check"}) EXPECT_NE(help.out.find(cmd), std::string::npos);
  const CliResult sub = runCli({"dynamics", "--help"});
  EXPECT_EQ(sub.status, 0);
  EXPECT_NE(sub.out.find("--q"), std::string::npos);
  const CliResult version = runCli({"--version"});
  EXPECT_EQ(version.status, 0);
  EXPECT_NE(version.out.find(SPINDLE_VERSION), std::string::npos);
}

}  // namespace
}  // namespace spindle::test
