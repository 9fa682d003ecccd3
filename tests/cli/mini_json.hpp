#pragma once
// A minimal JSON reader, enough to check the CLI's --json output without external tools.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace spindle::test {

struct JsonValue {
  enum class Kind { Null, Bool, Number, String, Array, Object };
  Kind kind = Kind::Null;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> array;
  std::vector<std::pair<std::string, JsonValue>> object;  // in document order

  bool isNull() const { return kind == Kind::Null; }
  bool has(const std::string& key) const;
  /// Member / element access; throws std::runtime_error if absent or of the wrong kind.
  const JsonValue& operator[](const std::string& key) const;
  const JsonValue& operator[](std::size_t i) const;
  double num() const;
  const std::string& str() const;
  std::vector<double> numbers() const;  ///< an array of numbers
};

/// Parses text holding exactly one JSON value (surrounding whitespace allowed); throws
/// std::runtime_error with the offset of the first syntax error.
JsonValue parseJson(std::string_view text);

}  // namespace spindle::test
