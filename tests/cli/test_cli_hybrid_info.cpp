// `spindle info` and `spindle check` on hybrid robots (URDF + submechanism YAML, or SMURF).

#include <gtest/gtest.h>

#include <fstream>

#include "cli_hybrid_models.hpp"
#include "cli_models.hpp"
#include "cli_runner.hpp"
#include "mini_json.hpp"
#include "test_models.hpp"

namespace spindle::test {
namespace {

std::vector<std::string> strings(const JsonValue& v) {
  std::vector<std::string> out;
  for (const JsonValue& s : v.array) out.push_back(s.str());
  return out;
}

TEST(CliHybridInfo, JsonGivesTheSizesAndModulesOfTheNumericalRh5Leg) {
  const HybridFiles f = rh5NumericalLeg();
  const CliResult r = runCli(hybridArgs("info", f, {"--json"}));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const JsonValue v = parseJson(r.out);
  EXPECT_EQ(v["n"].num(), 18);
  EXPECT_EQ(v["m"].num(), 6);
  EXPECT_EQ(v["p"].num(), 6);
  EXPECT_EQ(v["loops"].num(), 4);
  ASSERT_EQ(v["modules"].array.size(), 4u);
  const char* types[4] = {"RR", "NUMERICAL", "NUMERICAL", "NUMERICAL"};
  const char* canonical[4] = {"serial", "NUMERICAL", "NUMERICAL", "NUMERICAL"};
  const int loops[4] = {0, 1, 1, 2};
  const HybridModel hm = f.load();
  for (std::size_t i = 0; i < 4; ++i) {
    const JsonValue& mod = v["modules"][i];
    const ModuleSpec& spec = hm.modules[i]->spec();
    EXPECT_EQ(mod["type"].str(), types[i]) << i;
    EXPECT_EQ(mod["canonical_type"].str(), canonical[i]) << i;
    EXPECT_EQ(mod["loops"].num(), loops[i]) << i;
    EXPECT_EQ(mod["name"].str(), spec.name);
    EXPECT_EQ(mod["contextual_name"].str(), spec.contextual_name);
    EXPECT_EQ(mod["n"].num(), hm.modules[i]->n());
    EXPECT_EQ(mod["m"].num(), hm.modules[i]->m());
    EXPECT_EQ(mod["p"].num(), hm.modules[i]->p());
    EXPECT_EQ(strings(mod["spanning_tree"]), spec.spanning_tree);
    EXPECT_EQ(strings(mod["independent"]), spec.independent);
    EXPECT_EQ(strings(mod["active"]), spec.active);
  }
  EXPECT_EQ(v["modules"][3]["contextual_name"].str(), "left_ankle_joint");
  EXPECT_EQ(strings(v["y_names"]), hm.y_names);
  EXPECT_EQ(strings(v["u_names"]), hm.u_names);
  EXPECT_EQ(strings(v["warnings"]), hm.warnings);
}

TEST(CliHybridInfo, TextIsTheModuleTableWithTotals) {
  const CliResult r = runCli(hybridArgs("info", rh5NumericalLeg()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("n = 18, m = 6, p = 6, loops = 4"), std::string::npos) << r.out;
  for (const char* s : {"left_hip01_joint", "two_revolute_joints", "left_knee_joint", "lambda_mechanism", "rh5_ankle",
                        "NUMERICAL", "total", "LLAnkle_Act2", "warnings:"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(CliHybridInfo, FreeFlyerPositionsAreSevenNamedEntries) {
  const CliResult r = runCli(hybridArgs("info", hyper2Floating(), {"--json"}));
  ASSERT_EQ(r.status, 0) << r.err;
  const JsonValue v = parseJson(r.out);
  EXPECT_EQ(v["modules"][0]["canonical_type"].str(), "free-flyer");
  EXPECT_EQ(v["nqy"].num(), v["m"].num() + 1);
  const auto pos = strings(v["y_position_names"]);
  ASSERT_GE(pos.size(), 7u);
  EXPECT_NE(pos[0].find("_x"), std::string::npos) << pos[0];
  EXPECT_NE(pos[6].find("_qw"), std::string::npos) << pos[6];
}

TEST(CliHybridInfo, SmurfNamesTheSameModel) {
  const HybridFiles f = rh5NumericalLeg();
  const std::string smurf = spindle::test::tempPath("spindle_cli_rh5.smurf");
  std::ofstream(smurf) << "modelname: RH5\nfiles:\n- " << f.urdf << "\n- " << f.yml << "\n";
  const CliResult a = runCli({"info", smurf, "--json"});
  const CliResult b = runCli(hybridArgs("info", f, {"--json"}));
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

TEST(CliHybridInfo, TreeInfoStillWorksOnTheSameUrdf) {
  const CliResult r = runCli({"info", rh5NumericalLeg().urdf, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(parseJson(r.out)["nv"].num(), 18);
}

TEST(CliHybridCheck, ModuleTreeMismatchFailsNamingLLHip3) {
  const HybridFiles f = rh5NumericalLeg();
  const CliResult r = runCli(hybridArgs("check", f));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const auto out = lines(r.out);
  EXPECT_EQ(out.size(), f.load().warnings.size()) << "one line per problem:\n" << r.out;
  bool named = false;
  for (const std::string& line : out) named = named || line.find("LLHip3") != std::string::npos;
  EXPECT_TRUE(named) << r.out;
}

TEST(CliHybridCheck, ImplausibleTreeInertiasFailNamingTheUrdf) {
  const HybridFiles f = rh5TreeNumericalLeg();
  const CliResult r = runCli(hybridArgs("check", f));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const auto out = lines(r.out);
  EXPECT_EQ(out.size(), f.load().warnings.size()) << r.out;
  bool named = false;
  for (const std::string& line : out)
    named = named ||
            (line.rfind(f.urdf + ": link 'LLAnkle_E11_Link'", 0) == 0 && line.find("indefinite") != std::string::npos);
  EXPECT_TRUE(named) << r.out;
}

TEST(CliHybridCheck, PlausibleModelPassesWithOneOkLine) {
  // The KUKA arm as one serial module: a hybrid model without any warning.
  const std::string yml = spindle::test::tempPath("spindle_cli_kuka_serial.yml");
  std::ofstream out(yml);
  out << "submechanisms:\n- name: arm\n  type: 7R\n  contextual_name: kuka_arm\n";
  for (const char* key : {"jointnames_spanningtree", "jointnames_independent", "jointnames_active"}) {
    out << "  " << key << ": [";
    for (int k = 1; k <= 7; ++k) out << (k > 1 ? ", " : "") << "kuka_lbr_l_joint_" << k;
    out << "]\n";
  }
  out.close();
  const CliResult r = runCli({"check", kukaUrdf(), yml});
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  const auto lines_out = lines(r.out);
  ASSERT_EQ(lines_out.size(), 1u) << r.out;
  EXPECT_EQ(lines_out[0].rfind(yml + ": OK: hybrid model 'kuka_iiwa', 1 module, n = 7, m = 7, p = 7, loops = 0", 0), 0u)
      << lines_out[0];
}

TEST(CliHybridCheck, FileThatDoesNotLoadIsOneProblem) {
  const std::string yml = spindle::test::tempPath("spindle_cli_broken.yml");
  std::ofstream(yml) << "submechanisms:\n- name: [unclosed\n";
  const CliResult r = runCli({"check", rh5NumericalLeg().urdf, yml});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 1u) << r.out;
  EXPECT_NE(out[0].find("spindle_cli_broken.yml"), std::string::npos) << out[0];
}

}  // namespace
}  // namespace spindle::test

namespace spindle::test {
namespace {

// Book Table 18.1 with the published models: the RH5 leg and both legs as printed (the legs with
// the free flyer of rh5_legs_hybrid.yml add 6 to n and m); the full RH5 of arc-opt-wbc is a later
// version than the book's (83/38/32 with its free flyer against the printed 71/29/29), with the same
// 14 loops.
TEST(CliHybridInfo, Table18_1SizesOfThePublishedRh5Models) {
  struct Row {
    const char* urdf;
    const char* yml;
    int n, m, p, loops;
  };
  const Row rows[] = {
      {"dfki-hyrodyn/robot/leg/urdf/leg.urdf", "arc-opt-wbc/models/rh5/hyrodyn/rh5_single_leg_hybrid.yml", 18, 6, 6, 4},
      {"arc-opt-wbc/models/rh5/urdf/rh5_legs_hybrid.urdf", "arc-opt-wbc/models/rh5/hyrodyn/rh5_legs_hybrid.yml", 36 + 6,
       12 + 6, 12, 8},
      {"arc-opt-wbc/models/rh5/urdf/rh5_hybrid.urdf", "arc-opt-wbc/models/rh5/hyrodyn/rh5_hybrid.yml", 83, 38, 32, 14},
  };
  for (const Row& row : rows) {
    const CliResult r = runCli({"info", modelPath(row.urdf), modelPath(row.yml), "--json"});
    ASSERT_EQ(r.status, 0) << row.yml << ": " << r.err;
    const JsonValue v = parseJson(r.out);
    EXPECT_EQ(v["n"].num(), row.n) << row.yml;
    EXPECT_EQ(v["m"].num(), row.m) << row.yml;
    EXPECT_EQ(v["p"].num(), row.p) << row.yml;
    EXPECT_EQ(v["loops"].num(), row.loops) << row.yml;
  }
}

}  // namespace
}  // namespace spindle::test
