#include "json_writer.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace spindle::cli {

std::string formatExact(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

void JsonWriter::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ << ',';
    first_.back() = false;
  }
}

JsonWriter& JsonWriter::beginObject() {
  separate();
  out_ << '{';
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::endObject() {
  out_ << '}';
  first_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::beginArray() {
  separate();
  out_ << '[';
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::endArray() {
  out_ << ']';
  first_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view name) {
  string(name);
  out_ << ':';
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::number(double x) {
  if (!std::isfinite(x)) return null();
  separate();
  out_ << formatExact(x);
  return *this;
}

JsonWriter& JsonWriter::integer(long long n) {
  separate();
  out_ << n;
  return *this;
}

JsonWriter& JsonWriter::boolean(bool b) {
  separate();
  out_ << (b ? "true" : "false");
  return *this;
}

JsonWriter& JsonWriter::null() {
  separate();
  out_ << "null";
  return *this;
}

JsonWriter& JsonWriter::string(std::string_view s) {
  separate();
  out_ << '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out_ << "\\\""; break;
      case '\\': out_ << "\\\\"; break;
      case '\n': out_ << "\\n"; break;
      case '\r': out_ << "\\r"; break;
      case '\t': out_ << "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out_ << buf;
        } else {
          out_ << ch;  // UTF-8 passes through unchanged
        }
    }
  }
  out_ << '"';
  return *this;
}

JsonWriter& JsonWriter::numbers(std::span<const double> xs) {
  beginArray();
  for (const double x : xs) number(x);
  return endArray();
}

JsonWriter& JsonWriter::strings(const std::vector<std::string>& ss) {
  beginArray();
  for (const std::string& s : ss) string(s);
  return endArray();
}

}  // namespace spindle::cli
