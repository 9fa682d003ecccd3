#include "model_source.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "spindle/error.hpp"
#include "spindle/io/urdf.hpp"

namespace spindle::cli {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool isSmurf(const std::string& path) { return lowerExtension(path) == ".smurf"; }
bool isYaml(const std::string& path) { return lowerExtension(path) == ".yml" || lowerExtension(path) == ".yaml"; }

}  // namespace

void addModelArguments(CLI::App& command, ModelArgs& args, ModelForms forms) {
  const char* what = forms == ModelForms::Tree ? "Robot description (URDF file)"
                     : forms == ModelForms::Hybrid
                         ? "Hybrid robot: a URDF spanning tree (then SUBMECHANISMS) or a SMURF file"
                         : "Robot description: a URDF file, or a SMURF file for a hybrid robot";
  command.add_option("MODEL", args.path, what)->required()->check(CLI::ExistingFile);
  if (forms != ModelForms::Tree)
    command
        .add_option("SUBMECHANISMS", args.submechanisms,
                    "Submechanism YAML of the URDF (makes MODEL a hybrid, series-parallel robot)")
        ->check(CLI::ExistingFile);
  if (forms != ModelForms::Hybrid)
    command.add_flag("--floating-base", args.floating_base,
                     "Tree model: attach the root link to the world by a free-flyer joint (nq += 7, nv += 6)");
}

bool isHybrid(const ModelArgs& args) {
  const bool smurf = isSmurf(args.path);
  if (smurf && !args.submechanisms.empty())
    throw Error(args.path, "", "a SMURF file names its own submechanism file; give it alone");
  // Swapped positionals would otherwise surface as a puzzling URDF parse error of the YAML.
  if (isYaml(args.path) && !args.submechanisms.empty())
    throw Error(args.path, "", "give the URDF first, then the submechanism YAML");
  const bool hybrid = smurf || !args.submechanisms.empty();
  // A hybrid model's free flyer is a 3T+3R module of its submechanism file, not a loader option.
  if (hybrid && args.floating_base)
    throw Error(
        "--floating-base applies to URDF tree models; a hybrid robot's free flyer is a 3T+3R module "
        "of its submechanism file");
  return hybrid;
}

Model loadModel(const ModelArgs& args, bool strict) {
  if (isHybrid(args)) throw Error(args.path, "", "this command works on URDF tree models, not on hybrid models");
  UrdfOptions options;
  options.floating_base = args.floating_base;
  options.strict = strict;
  return loadUrdf(args.path, options);
}

HybridModel loadHybrid(const ModelArgs& args, bool strict) {
  if (!isHybrid(args))
    throw Error(args.path, "",
                "this command needs a hybrid model: give the URDF and its submechanism YAML, or a SMURF file");
  HybridOptions options;
  options.strict = strict;
  if (isSmurf(args.path)) return loadSmurfModel(args.path, options);
  return loadHybridModel(args.path, args.submechanisms, options);
}

}  // namespace spindle::cli
