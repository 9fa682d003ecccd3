#include "vector_parse.hpp"

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

namespace spindle::cli {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }
bool isSeparator(char c) { return c == ',' || isBlank(c); }

// Tokens end up in one-line error messages: keep them short and free of control bytes.
std::string printable(std::string_view token) {
  constexpr std::size_t kMax = 32;
  std::string out;
  for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    out += (c < 0x20 || c == 0x7f) ? '?' : static_cast<char>(c);
  }
  if (token.size() > kMax) out += "...";
  return out;
}

// `where` names the token in messages, e.g. "value 3 ('abc')".
double parseNumber(std::string_view token, const std::string& where) {
  std::string_view digits = token;
  // from_chars rejects a leading '+', which people do type ("+0.5").
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+') digits.remove_prefix(1);
  double x = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), x);
  if (ec == std::errc::result_out_of_range) throw VectorParseError(where + " is out of the range of a double");
  if (ec != std::errc() || end != digits.data() + digits.size()) throw VectorParseError(where + " is not a number");
  if (!std::isfinite(x)) throw VectorParseError(where + " is not finite; only finite numbers are allowed");
  return x;
}

}  // namespace

std::vector<double> parseNumberList(std::string_view text) {
  std::vector<double> values;
  std::size_t i = 0;
  bool comma_pending = false;  // a comma was read since the last value
  auto skipBlanks = [&] {
    while (i < text.size() && isBlank(text[i])) ++i;
  };
  skipBlanks();
  if (i < text.size() && text[i] == ',') throw VectorParseError("leading comma: value 1 is empty");
  while (i < text.size()) {
    if (text[i] == ',') {
      if (comma_pending)
        throw VectorParseError("two commas in a row: value " + std::to_string(values.size() + 1) + " is empty");
      comma_pending = true;
      ++i;
      skipBlanks();
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && !isSeparator(text[end])) ++end;
    const std::string_view token = text.substr(i, end - i);
    values.push_back(
        parseNumber(token, "value " + std::to_string(values.size() + 1) + " ('" + printable(token) + "')"));
    comma_pending = false;
    i = end;
    skipBlanks();
  }
  if (comma_pending) throw VectorParseError("trailing comma: value " + std::to_string(values.size() + 1) + " is empty");
  return values;
}

std::vector<double> parseVectorOption(std::string_view option, std::string_view text, std::size_t expected,
                                      std::string_view count_reason) {
  const std::string prefix = std::string(option) + ": ";
  std::vector<double> values;
  try {
    values = parseNumberList(text);
  } catch (const VectorParseError& e) {
    throw VectorParseError(prefix + e.what());
  }
  if (values.size() != expected) {
    std::string msg = prefix + "expected " + std::to_string(expected) + (expected == 1 ? " value" : " values");
    if (!count_reason.empty()) msg += " (" + std::string(count_reason) + ")";
    throw VectorParseError(msg + ", got " + std::to_string(values.size()));
  }
  return values;
}

double parseSingleNumber(std::string_view text) {
  std::size_t b = 0, e = text.size();
  while (b < e && isBlank(text[b])) ++b;
  while (e > b && isBlank(text[e - 1])) --e;
  const std::string_view token = text.substr(b, e - b);
  if (token.empty()) throw VectorParseError("empty value");
  // Appended piecewise: GCC 12 warns (-Wrestrict, falsely) about "'" + std::string + "'" here.
  std::string where(1, '\'');
  where.append(printable(token)).push_back('\'');
  return parseNumber(token, where);
}

}  // namespace spindle::cli
