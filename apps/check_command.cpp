// `spindle check MODEL`: a lint for a robot's CI. Every problem the strict loader would refuse
// is listed, not only the first one it stops at.

#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "model_source.hpp"
#include "spindle/error.hpp"
#include "text_table.hpp"

namespace spindle::cli {
namespace {

struct CheckArgs {
  ModelArgs model;
};

int check(const CheckArgs& args, std::ostream& out) {
  Model model;
  try {
    // Lenient load, so that every implausibility is collected in Model::warnings.
    model = loadModel(args.model, /*strict=*/false);
  } catch (const Error& e) {
    // A file that does not load at all is one problem; its message already reads "file: element: reason".
    out << oneLine(e.what()) << '\n';
    return kProblems;
  }
  for (const std::string& w : model.warnings) out << model.source_file << ": " << oneLine(w) << '\n';
  if (!model.warnings.empty()) return kProblems;
  out << model.source_file << ": OK: model '" << model.name << "', " << model.nbodies - 1 << " movable joints, nq = "
      << model.nq << ", nv = " << model.nv << ", mass " << formatShort(model.mass()) << " kg\n";
  return kOk;
}

}  // namespace

Command addCheckCommand(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Validate a model strictly: one line per problem and exit status 1 if there is any (warnings count)");
  addModelArguments(*cmd, args->model);
  return {cmd, [args] { return check(*args, std::cout); }};
}

}  // namespace spindle::cli
