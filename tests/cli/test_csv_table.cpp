// The CSV reader of --csv on its own (no binary involved).

#include <gtest/gtest.h>

#include <sstream>

#include "csv_table.hpp"

namespace spindle::cli {
namespace {

CsvTable parse(const std::string& text) {
  std::istringstream in(text);
  return parseCsv(in, "t.csv");
}

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const CsvError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, HeaderRowsCommentsBlanksQuotesAndCrlf) {
  const CsvTable t = parse("# comment\r\n \"y_a\" , y_b\r\n\r\n1, 2.5\r\n# again\n-3,+4\n");
  EXPECT_EQ(t.header, (std::vector<std::string>{"y_a", "y_b"}));
  EXPECT_EQ(t.header_line, 2u);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0].line, 4u);
  EXPECT_EQ(t.rows[1].line, 6u);
  EXPECT_EQ(t.number(0, 1), 2.5);
  EXPECT_EQ(t.number(1, 0), -3.0);
  EXPECT_EQ(t.number(1, 1), 4.0);
}

TEST(CsvTable, NoRowsIsAnEmptyTable) { EXPECT_TRUE(parse("a,b\n").rows.empty()); }

TEST(CsvTable, MalformedFilesAreOneLineErrors) {
  EXPECT_EQ(errorOf(""), "t.csv: no header line (the first line names the columns)");
  EXPECT_EQ(errorOf("a,,b\n"), "t.csv: header (line 1), column 2: the column has no name");
  EXPECT_EQ(errorOf("a,b,a\n"), "t.csv: header (line 1), column 3 'a': the name appears twice");
  EXPECT_EQ(errorOf("a,b\n1,2\n1\n"), "t.csv: row 2 (line 3): 1 cells, but the header has 2 columns");
}

TEST(CsvTable, BadCellsNameRowAndColumn) {
  const CsvTable t = parse("a,b\n1,x\n1,\n1,nan\n");
  auto err = [&](std::size_t row, std::size_t col) {
    try {
      t.number(row, col);
    } catch (const CsvError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(err(0, 1), "t.csv: row 1 (line 2), column 2 'b': 'x' is not a number");
  EXPECT_EQ(err(1, 1), "t.csv: row 2 (line 3), column 2 'b': empty value");
  EXPECT_NE(err(2, 1).find("not finite"), std::string::npos) << err(2, 1);
}

}  // namespace
}  // namespace spindle::cli
