// `spindle check MODEL [SUBMECHANISMS]`: a lint for a robot's CI. Every problem the strict loader
// would refuse is listed, not only the first one it stops at.

#include <algorithm>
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

int checkHybrid(const CheckArgs& args, std::ostream& out) {
  HybridModel hm;
  try {
    hm = loadHybrid(args.model, /*strict=*/false);  // lenient: collect every warning
  } catch (const Error& e) {
    out << oneLine(e.what()) << '\n';  // already "file: element: reason"
    return kProblems;
  }
  // The spanning tree's own warnings are about the URDF; the others (module/tree mismatches,
  // module notes) about the submechanism file.
  const auto& tree_warnings = hm.tree.warnings;
  for (const std::string& w : hm.warnings) {
    const bool tree = std::find(tree_warnings.begin(), tree_warnings.end(), w) != tree_warnings.end();
    out << (tree ? hm.urdf_file : hm.submechanism_file) << ": " << oneLine(w) << '\n';
  }
  if (!hm.warnings.empty()) return kProblems;
  out << hm.submechanism_file << ": OK: hybrid model '" << hm.tree.name << "', " << hm.moduleCount()
      << (hm.moduleCount() == 1 ? " module" : " modules") << ", n = " << hm.n() << ", m = " << hm.m << ", p = " << hm.p
      << ", loops = " << hm.loops << '\n';
  return kOk;
}

int check(const CheckArgs& args, std::ostream& out) {
  if (isHybrid(args.model)) return checkHybrid(args, out);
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
  out << model.source_file << ": OK: model '" << model.name << "', " << model.nbodies - 1
      << " movable joints, nq = " << model.nq << ", nv = " << model.nv << ", mass " << formatShort(model.mass())
      << " kg\n";
  return kOk;
}

}  // namespace

Command addCheckCommand(CLI::App& app) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Validate a model strictly: one line per problem and exit status 1 if there is any (warnings count)");
  addModelArguments(*cmd, args->model, ModelForms::TreeOrHybrid);
  return {cmd, [args] { return check(*args, std::cout); }};
}

}  // namespace spindle::cli
