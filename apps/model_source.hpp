#pragma once
// How the subcommands get their model: the one place to extend for SMURF or URDF + YAML.

#include <string>

#include <CLI/CLI.hpp>

#include "spindle/model/model.hpp"

namespace spindle::cli {

/// The command-line description of a model, shared by every subcommand.
struct ModelArgs {
  std::string path;            ///< MODEL: a URDF file for now
  bool floating_base = false;  ///< --floating-base: a free flyer between the world and the root link
};

/// Adds the MODEL positional argument and --floating-base to a subcommand. A MODEL that does not
/// exist is a command-line error, reported before any loading.
void addModelArguments(CLI::App& command, ModelArgs& args);

/// Loads the model; throws spindle::Error. With `strict`, the first physically implausible datum
/// is an error instead of an entry in Model::warnings.
Model loadModel(const ModelArgs& args, bool strict = false);

}  // namespace spindle::cli
