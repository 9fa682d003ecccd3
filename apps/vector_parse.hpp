#pragma once
// Parsing numeric vectors given on the command line ("0.1,0.2,0.3" or "0.1 0.2 0.3").
// Independent of the spindle library so that it can be unit-tested and fuzzed on its own.

#include <cstddef>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace spindle::cli {

/// A malformed vector argument; the message is one line and names the offending value.
class VectorParseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses finite numbers separated by commas and/or whitespace. A single comma may be surrounded
/// by whitespace; an empty field (",,", or a leading or trailing comma) is an error, as are
/// non-numbers, NaN, infinities and values outside the range of a double. An empty or all-blank
/// text is the empty vector.
std::vector<double> parseNumberList(std::string_view text);

/// parseNumberList, then checks the count. Every message starts with `option` ("--q: ...");
/// `count_reason` says where the expected count comes from, e.g. "model 'RH5' has nq = 18".
std::vector<double> parseVectorOption(std::string_view option, std::string_view text, std::size_t expected,
                                      std::string_view count_reason);

/// One finite number, optionally surrounded by blanks (a CSV cell). Messages quote the text:
/// "'abc' is not a number", "empty value".
double parseSingleNumber(std::string_view text);

}  // namespace spindle::cli
