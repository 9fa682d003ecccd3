// The `spindle` command-line tool. Exit status: 0 success, 1 `check` found problems, 2 any error;
// errors are one line "spindle: error: <message>" on stderr.

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "text_table.hpp"

namespace {

int fail(const std::string& message) {
  std::cerr << "spindle: error: " << spindle::cli::oneLine(message) << std::endl;
  return spindle::cli::kError;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace spindle::cli;
  CLI::App app(
      "Rigid-body dynamics of robot descriptions: URDF trees, and series-parallel hybrid robots "
      "(URDF + submechanism YAML, or SMURF)",
      "spindle");
  app.set_version_flag("--version", SPINDLE_VERSION);
  app.require_subcommand(1);
  app.footer("Exit status: 0 success, 1 'check' found problems, 2 error.");

  const std::vector<Command> commands{addInfoCommand(app),   addDynamicsCommand(app), addCheckCommand(app),
                                      addStateCommand(app),  addIdynCommand(app),     addFdynCommand(app),
                                      addAnalyzeCommand(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --version
    // CLI11 says "A subcommand is required" for a misspelt one, which hides the typo.
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands().empty())
      return fail(std::string("unknown subcommand '") + argv[1] +
                  "' (expected info, dynamics, check, state, idyn, fdyn or analyze)");
    return fail(e.what());
  }

  try {
    for (const Command& command : commands) {
      if (!command.parser->parsed()) continue;
      const int status = command.run();
      std::cout.flush();
      if (!std::cout) return fail("cannot write the output");
      return status;
    }
    return fail("no subcommand given");  // unreachable: require_subcommand(1)
  } catch (const std::exception& e) {
    // spindle::Error and VectorParseError messages already name the file, element or option.
    return fail(e.what());
  } catch (...) {
    return fail("unknown internal error");
  }
}
