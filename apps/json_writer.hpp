#pragma once
// A small streaming JSON writer for the --json outputs: compact, one object per run.

#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace spindle::cli {

/// Writes JSON to a stream, inserting the commas and colons. Doubles are written with %.17g so
/// that they read back bit-exact; non-finite doubles (e.g. absent joint limits) become null,
/// since JSON has no infinity. Misuse (a value where a key is due) is the caller's bug and is
/// not diagnosed.
class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(std::string_view name);

  JsonWriter& number(double x);
  JsonWriter& integer(long long n);
  JsonWriter& boolean(bool b);
  JsonWriter& string(std::string_view s);
  JsonWriter& null();
  JsonWriter& numbers(std::span<const double> xs);
  JsonWriter& strings(const std::vector<std::string>& ss);

 private:
  void separate();  // the comma before a value or key, unless it is the first in its container

  std::ostream& out_;
  std::vector<bool> first_;  // per open container: nothing written in it yet
  bool after_key_ = false;
};

/// x formatted as %.17g, or "nan" / "inf" / "-inf".
std::string formatExact(double x);

}  // namespace spindle::cli
