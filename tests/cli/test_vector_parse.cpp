// The command-line vector parser on its own (no binary involved).

#include <gtest/gtest.h>

#include <string>

#include "vector_parse.hpp"

namespace spindle::cli {
namespace {

using V = std::vector<double>;

std::string errorOf(std::string_view text) {
  try {
    parseNumberList(text);
  } catch (const VectorParseError& e) {
    return e.what();
  }
  return "";
}

TEST(VectorParse, AcceptsCommasSpacesAndBoth) {
  EXPECT_EQ(parseNumberList("0.1,0.2,0.3"), (V{0.1, 0.2, 0.3}));
  EXPECT_EQ(parseNumberList("0.1 0.2\t0.3"), (V{0.1, 0.2, 0.3}));
  EXPECT_EQ(parseNumberList("  0.1 , 0.2,  0.3  "), (V{0.1, 0.2, 0.3}));
  EXPECT_EQ(parseNumberList("\n1\r\n2\n"), (V{1, 2}));
}

TEST(VectorParse, AcceptsSignsExponentsAndBareDecimalPoints) {
  EXPECT_EQ(parseNumberList("-1,+2,3e-2,-4.5E+1,.5,6."), (V{-1, 2, 0.03, -45, 0.5, 6}));
  EXPECT_EQ(parseNumberList("0.30000000000000004"), (V{0.30000000000000004}));
}

TEST(VectorParse, EmptyTextIsTheEmptyVector) {
  EXPECT_TRUE(parseNumberList("").empty());
  EXPECT_TRUE(parseNumberList("  \t ").empty());
}

TEST(VectorParse, RejectsEmptyFields) {
  EXPECT_NE(errorOf(",1").find("leading comma"), std::string::npos);
  EXPECT_NE(errorOf("1,").find("trailing comma"), std::string::npos);
  EXPECT_NE(errorOf("1,,2").find("value 2 is empty"), std::string::npos);
  EXPECT_NE(errorOf("1 , , 2").find("two commas"), std::string::npos);
  EXPECT_NE(errorOf(",").find("empty"), std::string::npos);
}

TEST(VectorParse, RejectsNonNumbersNamingThem) {
  EXPECT_EQ(errorOf("1,abc"), "value 2 ('abc') is not a number");
  EXPECT_EQ(errorOf("1.2.3"), "value 1 ('1.2.3') is not a number");
  EXPECT_NE(errorOf("0x10").find("not a number"), std::string::npos);
  EXPECT_NE(errorOf("1;2").find("not a number"), std::string::npos);
  EXPECT_NE(errorOf("+-1").find("not a number"), std::string::npos);
  EXPECT_NE(errorOf("-").find("not a number"), std::string::npos);
  EXPECT_NE(errorOf("1e").find("not a number"), std::string::npos);
}

TEST(VectorParse, RejectsNonFiniteAndOverflow) {
  for (const char* bad : {"nan", "NaN", "-nan", "inf", "-inf", "Infinity", "nan(0x1)"})
    EXPECT_NE(errorOf(std::string("1 ") + bad).find("value 2"), std::string::npos) << bad;
  EXPECT_NE(errorOf("1e999").find("out of the range"), std::string::npos);
  EXPECT_NE(errorOf("-1e999").find("out of the range"), std::string::npos);
}

TEST(VectorParse, MessagesStayShortAndPrintable) {
  const std::string msg = errorOf(std::string(1000, 'x'));
  EXPECT_LT(msg.size(), 100u);
  EXPECT_NE(msg.find("..."), std::string::npos);
  const std::string ctl = errorOf(std::string("1\x01", 2));
  EXPECT_EQ(ctl.find('\x01'), std::string::npos);
}

TEST(VectorParse, OptionPrefixAndCountCheck) {
  EXPECT_EQ(parseVectorOption("--q", "1,2,3", 3, "model 'm' has nq = 3"), (V{1, 2, 3}));
  try {
    parseVectorOption("--q", "1,2,3", 18, "model 'RH5' has nq = 18");
    FAIL() << "no exception";
  } catch (const VectorParseError& e) {
    EXPECT_STREQ(e.what(), "--q: expected 18 values (model 'RH5' has nq = 18), got 3");
  }
  try {
    parseVectorOption("--v", "1,x", 2, "");
    FAIL() << "no exception";
  } catch (const VectorParseError& e) {
    EXPECT_STREQ(e.what(), "--v: value 2 ('x') is not a number");
  }
}

}  // namespace
}  // namespace spindle::cli
