// The JSON writer, read back with the tests' own JSON reader.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "json_writer.hpp"
#include "mini_json.hpp"

namespace spindle::cli {
namespace {

TEST(JsonWriter, NestsWithCommasAndRoundTripsDoubles) {
  std::ostringstream out;
  JsonWriter j(out);
  const double xs[] = {0.1, -1e-300, 1.0 / 3.0, 12345678.901234567};
  j.beginObject();
  j.key("a").numbers(xs);
  j.key("b").beginArray().beginArray().integer(1).integer(2).endArray().beginArray().endArray().endArray();
  j.key("c").beginObject().key("t").boolean(true).key("f").boolean(false).key("n").null().endObject();
  j.key("empty").beginObject().endObject();
  j.endObject();
  EXPECT_EQ(out.str().find(' '), std::string::npos) << out.str();

  const test::JsonValue v = test::parseJson(out.str());
  const std::vector<double> back = v["a"].numbers();
  ASSERT_EQ(back.size(), 4u);
  for (std::size_t i = 0; i < back.size(); ++i) EXPECT_EQ(back[i], xs[i]);  // bit-exact
  EXPECT_EQ(v["b"][0].numbers(), (std::vector<double>{1, 2}));
  EXPECT_TRUE(v["b"][1].array.empty());
  EXPECT_TRUE(v["c"]["t"].boolean);
  EXPECT_FALSE(v["c"]["f"].boolean);
  EXPECT_TRUE(v["c"]["n"].isNull());
  EXPECT_TRUE(v["empty"].object.empty());
}

TEST(JsonWriter, NonFiniteNumbersBecomeNull) {
  std::ostringstream out;
  JsonWriter j(out);
  const double inf = std::numeric_limits<double>::infinity();
  const double xs[] = {-inf, inf, std::nan("")};
  j.numbers(xs);
  EXPECT_EQ(out.str(), "[null,null,null]");
}

TEST(JsonWriter, EscapesStrings) {
  std::ostringstream out;
  JsonWriter j(out);
  const std::string s = "q\"uote\\ back\nline\ttab \x01 \xc3\xa9";
  j.beginObject().key("k\"ey").string(s).endObject();
  const test::JsonValue v = test::parseJson(out.str());
  EXPECT_EQ(v["k\"ey"].str(), s);
}

}  // namespace
}  // namespace spindle::cli
