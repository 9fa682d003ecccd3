// `--csv FILE`: one computation per row, equal to the single calls; errors name file, row, column.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "cli_hybrid_models.hpp"
#include "cli_runner.hpp"
#include "mini_json.hpp"
#include "test_models.hpp"

namespace spindle::test {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  return cells;
}

std::string writeFile(const std::string& name, const std::string& text) {
  return spindle::test::writeTempFile(name, text);
}

std::string number(double x) { return joinNumbers({x}); }

TEST(CliHybridCsv, ThreeRowsEqualThreeSingleCalls) {
  const HybridFiles f = rh5NumericalLeg();
  const HybridModel hm = f.load();
  std::mt19937 rng(11);
  // Columns deliberately not in module order, velocities before positions.
  std::vector<std::string> header;
  for (const std::string& n : hm.y_names) header.push_back("yd_" + n);
  for (auto it = hm.y_names.rbegin(); it != hm.y_names.rend(); ++it) header.push_back("y_" + *it);
  std::string csv = "# three states of the RH5 leg\n";
  for (std::size_t c = 0; c < header.size(); ++c) csv += (c ? "," : "") + header[c];
  csv += "\r\n";  // CRLF, as spreadsheets write
  std::vector<std::pair<VectorX, VectorX>> states;
  for (int row = 0; row < 3; ++row) {
    VectorX y = 0.2 * randomVector(6, rng), yd = randomVector(6, rng);
    states.emplace_back(y, yd);
    for (int k = 0; k < 6; ++k) csv += (k ? "," : "") + number(yd[k]);
    for (int k = 5; k >= 0; --k) csv += "," + number(y[k]);
    csv += "\n";
  }
  const std::string path = writeFile("spindle_cli_three_rows.csv", csv);
  const CliResult r = runCli(hybridArgs("idyn", f, {"--csv", path}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 4u) << r.out;
  const std::vector<std::string> names = split(out[0]);
  EXPECT_EQ(names.front(), "tau_u_" + hm.u_names.front());
  for (int row = 0; row < 3; ++row) {
    const std::vector<std::string> cells = split(out[static_cast<std::size_t>(row) + 1]);
    ASSERT_EQ(cells.size(), names.size());
    const JsonValue single = parseJson(
        runCli(hybridArgs("idyn", f,
                          {"--y", joinNumbers({states[row].first.data(), states[row].first.data() + 6}), "--yd",
                           joinNumbers({states[row].second.data(), states[row].second.data() + 6}), "--json"}))
            .out);
    std::size_t c = 0;
    for (const char* key : {"tau_u", "tau_y", "tau"})
      for (const double expected : single[key].numbers()) {
        EXPECT_NEAR(std::stod(cells[c]), expected, 1e-12 * std::max(1.0, std::abs(expected)))
            << names[c] << " row " << row;
        ++c;
      }
    EXPECT_EQ(c, cells.size());
  }
}

TEST(CliHybridCsv, FdynReadsActuatorForceColumns) {
  const HybridFiles f = rh5NumericalLeg();
  const HybridModel hm = f.load();
  std::string csv;
  for (const std::string& n : hm.y_names) csv += "y_" + n + ",";
  for (std::size_t k = 0; k < hm.u_names.size(); ++k) csv += (k ? "," : "") + ("tau_u_" + hm.u_names[k]);
  csv += "\n0,0,0,0.3,0,0,1,2,3,4,5,6\n";
  const CliResult r = runCli(hybridArgs("fdyn", f, {"--csv", writeFile("spindle_cli_fdyn.csv", csv)}));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_EQ(out.size(), 2u) << r.out;
  const JsonValue single =
      parseJson(runCli(hybridArgs("fdyn", f, {"--y", "0,0,0,0.3,0,0", "--tau", "1,2,3,4,5,6", "--json"})).out);
  const std::vector<std::string> cells = split(out[1]);
  ASSERT_EQ(split(out[0])[0], "ydd_" + hm.y_names[0]);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(std::stod(cells[k]), single["ydd"].numbers()[k]) << k;
}

void expectCsvError(const std::vector<std::string>& args, const std::vector<std::string>& mentions) {
  const CliResult r = runCli(args);
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(r.out.empty()) << "nothing on stdout, not even the rows before the error:\n" << r.out;
  const auto err = lines(r.err);
  ASSERT_EQ(err.size(), 1u) << r.err;
  for (const std::string& m : mentions) EXPECT_NE(err[0].find(m), std::string::npos) << "'" << m << "' in: " << err[0];
}

TEST(CliHybridCsv, ErrorsNameTheFileRowAndColumn) {
  const HybridFiles f = rh5NumericalLeg();
  const std::string header = "y_LLHip1,y_LLHip2,y_LLHip3,y_LLKnee,y_LLAnkleRoll,y_LLAnklePitch\n";
  const std::string bad_number = writeFile("spindle_cli_bad_number.csv", header + "0,0,0,0,0,0\n0,0,0,zero,0,0\n");
  expectCsvError(hybridArgs("idyn", f, {"--csv", bad_number}),
                 {"spindle_cli_bad_number.csv", "row 2 (line 3)", "column 4 'y_LLKnee'", "'zero' is not a number"});
  const std::string short_row = writeFile("spindle_cli_short_row.csv", header + "0,0,0,0,0\n");
  expectCsvError(hybridArgs("idyn", f, {"--csv", short_row}),
                 {"spindle_cli_short_row.csv", "row 1", "5 cells", "6 columns"});
  const std::string missing = writeFile("spindle_cli_missing_column.csv", "y_LLHip1,y_LLHip2\n0,0\n");
  expectCsvError(hybridArgs("idyn", f, {"--csv", missing}),
                 {"spindle_cli_missing_column.csv", "'y_LLHip3' is missing"});
  const std::string unknown = writeFile("spindle_cli_unknown_column.csv", "y_LLHip1,y_Knee\n0,0\n");
  expectCsvError(hybridArgs("idyn", f, {"--csv", unknown}), {"column 2 'y_Knee'", "not an input"});
  expectCsvError(hybridArgs("idyn", f, {"--csv", bad_number, "--y", "0,0,0,0,0,0"}), {"--csv"});
}

TEST(CliHybridCsv, NumericalFailureNamesTheRowAndModule) {
  const HybridFiles f = hyper2();
  const HybridModel hm = f.load();
  std::string csv, ok, far;
  for (int k = 0; k < hm.m; ++k) {
    csv += (k ? "," : "") + ("y_" + hm.y_names[static_cast<std::size_t>(k)]);
    ok += k ? ",0" : "0";
    far += k ? (k == 3 ? ",10" : ",0") : "0";  // entry 3: the left knee, 10 rad
  }
  ASSERT_EQ(hm.y_names[3], "LLKnee");
  const std::string path = writeFile("spindle_cli_far_knee.csv", csv + "\n" + ok + "\n" + far + "\n");
  expectCsvError(hybridArgs("idyn", f, {"--csv", path}),
                 {"spindle_cli_far_knee.csv", "row 2 (line 3)", "left_knee_joint"});
}

}  // namespace
}  // namespace spindle::test
