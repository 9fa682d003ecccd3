#pragma once
// How the subcommands get their model: the one place that knows the three forms of MODEL
// (a URDF tree, a URDF plus a submechanism YAML, a SMURF file) and how each is loaded.

#include <string>

#include <CLI/CLI.hpp>

#include "spindle/hybrid/hybrid_model.hpp"
#include "spindle/model/model.hpp"

namespace spindle::cli {

/// The command-line description of a model, shared by every subcommand.
struct ModelArgs {
  std::string path;            ///< MODEL: a URDF file or a SMURF file
  std::string submechanisms;   ///< optional second positional: the submechanism YAML of a URDF
  bool floating_base = false;  ///< --floating-base (tree models only)
};

/// Which forms of MODEL a subcommand accepts.
enum class ModelForms { Tree, TreeOrHybrid, Hybrid };

/// Adds MODEL (and, unless `forms` is Tree, the optional SUBMECHANISMS positional) and, unless
/// `forms` is Hybrid, --floating-base. Files that do not exist are command-line errors, reported
/// before any loading.
void addModelArguments(CLI::App& command, ModelArgs& args, ModelForms forms = ModelForms::Tree);

/// True if the arguments name a hybrid model (URDF + YAML, or SMURF). Throws spindle::Error for
/// a combination that is neither (e.g. --floating-base with a hybrid model).
bool isHybrid(const ModelArgs& args);

/// Loads a tree model; throws spindle::Error (also if the arguments name a hybrid model). With
/// `strict`, the first physically implausible datum is an error instead of a Model::warnings entry.
Model loadModel(const ModelArgs& args, bool strict = false);

/// Loads a hybrid model; throws spindle::Error (also if the arguments name only a URDF).
HybridModel loadHybrid(const ModelArgs& args, bool strict = false);

}  // namespace spindle::cli
