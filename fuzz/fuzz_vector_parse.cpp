// Fuzzes the parsers of command-line vectors (apps/vector_parse.hpp): parseNumberList,
// parseVectorOption and parseSingleNumber. Input: the argument text; the first byte is the
// expected count for parseVectorOption. VectorParseError is the accepted outcome; any other
// exception, a crash, a sanitizer report or a non-finite value accepted is a bug.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "vector_parse.hpp"

using spindle::cli::VectorParseError;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t expected = data[0] % 32;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  bool list_ok = false;
  std::size_t count = 0;
  try {
    const std::vector<double> values = spindle::cli::parseNumberList(text);
    for (double x : values) SPINDLE_FUZZ_EXPECT(std::isfinite(x));
    list_ok = true;
    count = values.size();
  } catch (const VectorParseError& e) {
    const std::string_view message = e.what();
    SPINDLE_FUZZ_EXPECT(!message.empty() && message.find('\n') == std::string_view::npos);
  }
  try {
    const std::vector<double> values = spindle::cli::parseVectorOption("--q", text, expected, "fuzz");
    SPINDLE_FUZZ_EXPECT(list_ok && values.size() == expected && count == expected);
    for (double x : values) SPINDLE_FUZZ_EXPECT(std::isfinite(x));
  } catch (const VectorParseError& e) {
    const std::string_view message = e.what();
    SPINDLE_FUZZ_EXPECT(message.substr(0, 5) == "--q: ");
    SPINDLE_FUZZ_EXPECT(message.find('\n') == std::string_view::npos);
    SPINDLE_FUZZ_EXPECT(!list_ok || count != expected);
  }
  try {
    SPINDLE_FUZZ_EXPECT(std::isfinite(spindle::cli::parseSingleNumber(text)));
  } catch (const VectorParseError& e) {
    SPINDLE_FUZZ_EXPECT(std::string_view(e.what()).find('\n') == std::string_view::npos);
  }
  return 0;
}
