#pragma once
// Runs the built `spindle` executable and captures what it prints.

#include <string>
#include <vector>

namespace spindle::test {

struct CliResult {
  int status = -1;  ///< exit status; -N if killed by signal N
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs `spindle args...` (each argument passed verbatim, no shell expansion).
CliResult runCli(const std::vector<std::string>& args);

/// The lines of a text, without their '\n'.
std::vector<std::string> lines(const std::string& text);

/// Full-precision comma-separated text of numbers, for --q/--v/--a.
std::string joinNumbers(const std::vector<double>& x);

}  // namespace spindle::test
