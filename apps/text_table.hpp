#pragma once
// Column-aligned plain-text tables for the human-readable outputs.

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace spindle::cli {

class TextTable {
 public:
  enum class Align { Left, Right };
  struct Column {
    std::string header;
    Align align = Align::Left;
  };

  explicit TextTable(std::vector<Column> columns) : columns_(std::move(columns)) {}
  /// A row with one cell per column (missing cells are blank, extra cells are dropped).
  void addRow(std::vector<std::string> cells);
  /// Header, then the rows, each line indented by `indent` spaces; no trailing blanks.
  void print(std::ostream& out, int indent = 2) const;

 private:
  std::vector<Column> columns_;
  std::vector<std::vector<std::string>> rows_;
};

/// x with `digits` significant digits (%g), or "nan" / "inf" / "-inf"; for tables, where
/// --json gives full precision.
std::string formatShort(double x, int digits = 6);

/// `text` with line breaks and other control characters replaced by spaces, for outputs that
/// promise one line per message (library messages may quote multi-line parser output).
std::string oneLine(std::string_view text);

}  // namespace spindle::cli
