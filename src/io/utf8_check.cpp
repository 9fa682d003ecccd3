#include "utf8_check.hpp"

#include <string_view>

#include "spindle/error.hpp"

namespace spindle::detail {

namespace {

bool isContinuation(unsigned char c) { return (c & 0xC0U) == 0x80U; }

// Length of the well-formed sequence starting at text[i], or 0 if it is ill-formed. The ranges of
// the second byte after E0, ED, F0 and F4 exclude overlong forms, surrogates and > U+10FFFF.
std::size_t sequenceLength(const std::string& text, std::size_t i) {
  const auto at = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = at(i);
  if (c < 0x80U) return 1;
  std::size_t len = 0;
  unsigned char lo = 0x80U;
  unsigned char hi = 0xBFU;
  if (c >= 0xC2U && c <= 0xDFU) {
    len = 2;
  } else if (c >= 0xE0U && c <= 0xEFU) {
    len = 3;
    if (c == 0xE0U) lo = 0xA0U;
    if (c == 0xEDU) hi = 0x9FU;
  } else if (c >= 0xF0U && c <= 0xF4U) {
    len = 4;
    if (c == 0xF0U) lo = 0x90U;
    if (c == 0xF4U) hi = 0x8FU;
  } else {
    return 0;  // a stray continuation byte, C0/C1 (overlong) or F5..FF
  }
  if (i + len > text.size()) return 0;
  if (at(i + 1) < lo || at(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < len; ++k) {
    if (!isContinuation(at(i + k))) return 0;
  }
  return len;
}

// "0xAB": a byte as the error message shows it.
std::string hexByte(unsigned char c) {
  constexpr std::string_view kDigits = "0123456789ABCDEF";
  std::string hex = "0x";
  hex += kDigits[c >> 4U];
  hex += kDigits[c & 0x0FU];
  return hex;
}

}  // namespace

void checkUtf8(const std::string& text, const std::string& file) {
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t len = sequenceLength(text, i);
    if (len == 0) {
      throw ParseError(
          file, "line " + std::to_string(line) + ", byte " + std::to_string(i),
          "not valid UTF-8 (byte " + hexByte(static_cast<unsigned char>(text[i])) + "); save the file as UTF-8");
    }
    if (text[i] == '\n') ++line;
    i += len;
  }
}

}  // namespace spindle::detail
