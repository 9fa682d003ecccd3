#include "model_source.hpp"

#include "spindle/io/urdf.hpp"

namespace spindle::cli {

void addModelArguments(CLI::App& command, ModelArgs& args) {
  command.add_option("MODEL", args.path, "Robot description (URDF file)")->required()->check(CLI::ExistingFile);
  command.add_flag("--floating-base", args.floating_base,
                   "Attach the root link to the world by a free-flyer joint (nq += 7, nv += 6)");
}

Model loadModel(const ModelArgs& args, bool strict) {
  UrdfOptions options;
  options.floating_base = args.floating_base;
  options.strict = strict;
  return loadUrdf(args.path, options);
}

}  // namespace spindle::cli
