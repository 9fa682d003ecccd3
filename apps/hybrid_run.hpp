#pragma once
// What the hybrid computations (state, idyn, fdyn) share: vector options or a CSV file of
// inputs, one fresh computation per input, output as tables, one JSON object or CSV rows.
//
// A command is a list of variants, e.g. `state` from y or from u. A variant names its input
// vectors (required, or zeros when absent) and its output vectors by key (hybrid_vectors.hpp);
// which variant runs follows from the options given, or from the CSV columns present.

#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "model_source.hpp"
#include "spindle/hybrid/hybrid_data.hpp"

namespace spindle::cli {

using InputValues = std::map<std::string, VectorX>;  ///< by key, sized and checked
using Compute = std::function<void(const HybridModel&, HybridData&, const InputValues&)>;

struct InputSpec {
  std::string key;
  bool required = true;  ///< else zeros when absent
};

struct Variant {
  std::vector<InputSpec> inputs;
  std::vector<std::string> outputs;  ///< keys read from HybridData after `compute`
  Compute compute;
};

struct HybridCommand {
  std::vector<Variant> variants;
  ModelArgs model;
  std::map<std::string, std::string> option;               ///< key -> "--y"
  std::map<std::string, std::optional<std::string>> text;  ///< key -> the option's value, if given
  std::map<std::string, CLI::Option*> parsed;              ///< key -> its CLI11 option
  std::string csv;
  bool json = false;
  /// Facts about the computation for the output (e.g. fdyn's "method"), as (key, value) strings
  /// from the loaded model: JSON members, and lines under the text header.
  std::function<std::vector<std::pair<std::string, std::string>>(const HybridModel&)> facts;
};

/// Adds the hybrid MODEL positionals to a subcommand.
void addHybridModel(CLI::App& app, HybridCommand& cmd);
/// Adds the vector option `option` (e.g. "--y") for input `key`.
void addVectorOption(CLI::App& app, HybridCommand& cmd, const std::string& key, const std::string& option,
                     const std::string& help);
/// Adds --y, --yd and, with `accelerations`, --ydd (the independent state every command takes).
void addIndependentStateOptions(CLI::App& app, HybridCommand& cmd, bool accelerations);
/// The help text's tail shared by the vector options.
inline constexpr const char* kVectorFormat = "; comma-separated, in the order of the submechanism file";
/// Adds --csv and --json, and makes options that share no variant exclude each other.
void finishHybridCommand(CLI::App& app, HybridCommand& cmd);

/// Help text that explains the CSV column scheme for this command.
std::string csvHelp(const HybridCommand& cmd);

/// Loads the model, runs and prints; throws spindle::Error, VectorParseError or CsvError (one line,
/// naming the option, or the file, row and column). Returns the exit status.
int runHybridCommand(const HybridCommand& cmd, std::ostream& out);

}  // namespace spindle::cli
