#include "csv_table.hpp"

#include <fstream>
#include <set>

#include "text_table.hpp"
#include "vector_parse.hpp"

namespace spindle::cli {
namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && isBlank(s[b])) ++b;
  while (e > b && isBlank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string cell = trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    // Spreadsheets and pandas quote some names; numbers and joint names need no inner quotes.
    if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') cell = trim(cell.substr(1, cell.size() - 2));
    cells.push_back(std::move(cell));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

// Names in messages stay short and on one line.
std::string shortName(const std::string& s) {
  const std::string one = oneLine(s);
  return one.size() > 48 ? one.substr(0, 48) + "..." : one;
}

}  // namespace

std::string CsvTable::where(std::size_t row) const {
  return path + ": row " + std::to_string(row + 1) + " (line " + std::to_string(rows[row].line) + ")";
}

std::string CsvTable::where(std::size_t row, std::size_t column) const {
  return where(row) + ", column " + std::to_string(column + 1) + " '" + shortName(header[column]) + "'";
}

double CsvTable::number(std::size_t row, std::size_t column) const {
  try {
    return parseSingleNumber(rows[row].cells[column]);
  } catch (const VectorParseError& e) {
    throw CsvError(where(row, column) + ": " + e.what());
  }
}

CsvTable parseCsv(std::istream& in, const std::string& path) {
  CsvTable table;
  table.path = path;
  std::size_t line_no = 0;
  bool have_header = false;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    const std::string content = trim(line);
    if (content.empty() || content[0] == '#') continue;
    std::vector<std::string> cells = splitCells(content);
    if (!have_header) {
      std::set<std::string> seen;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const std::string where =
            path + ": header (line " + std::to_string(line_no) + "), column " + std::to_string(c + 1);
        if (cells[c].empty()) throw CsvError(where + ": the column has no name");
        if (!seen.insert(cells[c]).second)
          throw CsvError(where + " '" + shortName(cells[c]) + "': the name appears twice");
      }
      table.header = std::move(cells);
      table.header_line = line_no;
      have_header = true;
      continue;
    }
    if (cells.size() != table.header.size())
      throw CsvError(path + ": row " + std::to_string(table.rows.size() + 1) + " (line " + std::to_string(line_no) +
                     "): " + std::to_string(cells.size()) + " cells, but the header has " +
                     std::to_string(table.header.size()) + " columns");
    table.rows.push_back({line_no, std::move(cells)});
  }
  if (in.bad()) throw CsvError(path + ": read error");
  if (!have_header) throw CsvError(path + ": no header line (the first line names the columns)");
  return table;
}

CsvTable readCsvFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CsvError(path + ": cannot open the file");
  return parseCsv(in, path);
}

}  // namespace spindle::cli
