// `spindle check`: status 0 with an OK line, or status 1 with one "file: element: reason" line
// per problem.

#include <gtest/gtest.h>

#include <fstream>

#include "cli_models.hpp"
#include "cli_runner.hpp"
#include "test_models.hpp"

namespace spindle::test {
namespace {

TEST(CliCheck, PlausibleModelsPass) {
  for (const std::string& path : {kukaUrdf(), rh5LegUrdf()}) {
    const CliResult r = runCli({"check", path});
    EXPECT_EQ(r.status, 0) << path << "\n" << r.out << r.err;
    const auto out = lines(r.out);
    ASSERT_EQ(out.size(), 1u) << r.out;
    EXPECT_EQ(out[0].rfind(path + ": OK", 0), 0u) << out[0];
  }
}

TEST(CliCheck, IndefiniteInertiaFailsNamingTheLink) {
  const std::string path = hyrodynLegUrdf();
  const CliResult r = runCli({"check", path});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const auto out = lines(r.out);
  EXPECT_EQ(out.size(), loadUrdf(path).warnings.size()) << "one line per problem";
  bool named = false;
  for (const std::string& line : out) {
    EXPECT_EQ(line.rfind(path + ": link '", 0), 0u) << line;
    named =
        named || (line.find("LLAnkle_E11_Link") != std::string::npos && line.find("indefinite") != std::string::npos);
  }
  EXPECT_TRUE(named) << r.out;
}

TEST(CliCheck, FileThatDoesNotLoadIsAProblem) {
  const std::string path = spindle::test::tempPath("spindle_cli_dangling_child.urdf");
  std::ofstream(path) << R"(<robot name="r"><link name="a"/>
    <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint></robot>)";
  const CliResult r = runCli({"check", path});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 1u) << r.out;
  EXPECT_EQ(out[0].rfind(path + ": joint 'j'", 0), 0u) << out[0];
}

}  // namespace
}  // namespace spindle::test
