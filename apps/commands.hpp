#pragma once
// The subcommands of the `spindle` tool. Each add*Command registers its subcommand and returns
// it with the function main() calls when that subcommand was selected.

#include <functional>

#include <CLI/CLI.hpp>

namespace spindle::cli {

/// Exit statuses: `check` uses kProblems for a model with problems; every error (bad command
/// line, unreadable model, bad vector) is kError.
enum ExitStatus : int { kOk = 0, kProblems = 1, kError = 2 };

/// Runs the selected subcommand and returns its exit status; may throw spindle::Error or
/// VectorParseError, which main() reports.
using CommandRunner = std::function<int()>;

struct Command {
  CLI::App* parser;  ///< owned by the parent CLI::App
  CommandRunner run;
};

Command addInfoCommand(CLI::App& app);
Command addDynamicsCommand(CLI::App& app);
Command addCheckCommand(CLI::App& app);
// Hybrid (series-parallel) robots: URDF + submechanism YAML, or SMURF.
Command addStateCommand(CLI::App& app);
Command addIdynCommand(CLI::App& app);
Command addFdynCommand(CLI::App& app);
/// `analyze` hands over to the Python report program (needs the Python module).
Command addAnalyzeCommand(CLI::App& app);

}  // namespace spindle::cli
