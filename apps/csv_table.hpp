#pragma once
// Reading the numeric CSV files of `--csv`: a header line naming the columns, then one row per
// computation. Independent of the spindle library so that it can be unit-tested on its own.
//
// Accepted: comma-separated cells, blanks around cells, CRLF line ends, blank lines and lines
// starting with '#' (skipped), a cell in double quotes (without commas or quotes inside). Every
// row must have as many cells as the header.

#include <cstddef>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace spindle::cli {

/// A malformed CSV file; the message is one line "<file>: <where>: <reason>".
class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CsvTable {
  struct Row {
    std::size_t line = 0;            ///< line in the file (1-based), for messages
    std::vector<std::string> cells;  ///< trimmed, unquoted; one per header column
  };
  std::string path;                 ///< as given, for messages
  std::size_t header_line = 0;      ///< line of the header
  std::vector<std::string> header;  ///< column names, trimmed and unquoted
  std::vector<Row> rows;

  /// "<file>: row R (line L)" for data row `row` (0-based index into rows).
  std::string where(std::size_t row) const;
  /// "<file>: row R (line L), column C '<name>'".
  std::string where(std::size_t row, std::size_t column) const;
  /// The cell as a finite number; throws CsvError naming the file, row and column.
  double number(std::size_t row, std::size_t column) const;
};

/// Parses CSV text; `path` only names the file in messages. Throws CsvError for a missing header,
/// an empty or duplicated column name, or a row with the wrong number of cells.
CsvTable parseCsv(std::istream& in, const std::string& path);
/// Reads a CSV file; throws CsvError if it cannot be opened.
CsvTable readCsvFile(const std::string& path);

}  // namespace spindle::cli
