// Fuzzes the CSV reader of `--csv` (apps/csv_table.hpp): parseCsv, then every cell through
// CsvTable::number. Input: the CSV text. CsvError is the accepted outcome; any other exception, a
// crash, a sanitizer report, a row whose cell count differs from the header, or a non-finite
// number accepted is a bug.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>

#include "csv_table.hpp"
#include "fuzz_check.hpp"

using spindle::cli::CsvError;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const spindle::cli::CsvTable table = spindle::cli::parseCsv(in, "fuzz.csv");
    SPINDLE_FUZZ_EXPECT(!table.header.empty());
    SPINDLE_FUZZ_EXPECT(table.header_line >= 1);
    std::set<std::string> names;
    for (const std::string& name : table.header) SPINDLE_FUZZ_EXPECT(!name.empty() && names.insert(name).second);
    std::size_t previous_line = table.header_line;
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
      SPINDLE_FUZZ_EXPECT(table.rows[r].cells.size() == table.header.size());
      SPINDLE_FUZZ_EXPECT(table.rows[r].line > previous_line);
      previous_line = table.rows[r].line;
      for (std::size_t c = 0; c < table.header.size(); ++c) {
        try {
          SPINDLE_FUZZ_EXPECT(std::isfinite(table.number(r, c)));
        } catch (const CsvError& e) {
          const std::string message = e.what();
          SPINDLE_FUZZ_EXPECT(message.rfind("fuzz.csv: row ", 0) == 0);
          SPINDLE_FUZZ_EXPECT(message.find('\n') == std::string::npos);
        }
      }
    }
  } catch (const CsvError& e) {
    const std::string message = e.what();
    SPINDLE_FUZZ_EXPECT(message.rfind("fuzz.csv: ", 0) == 0);
  }
  return 0;
}
