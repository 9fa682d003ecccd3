// `spindle analyze`: the robot analysis report. The report is written in Python (matplotlib draws
// the figures), so this subcommand hands its arguments to `python3 -m spindle.analyze` with the
// Python package of this build on PYTHONPATH; that program parses them and prints its own errors.

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "commands.hpp"
#include "spindle/error.hpp"

namespace spindle::cli {
namespace {

[[noreturn]] void runPython(const std::vector<std::string>& args) {
#if defined(SPINDLE_PYTHON_EXECUTABLE) && defined(SPINDLE_PYTHON_DIR)
  std::string path = SPINDLE_PYTHON_DIR;
  if (const char* old = std::getenv("PYTHONPATH"); old && *old) path.append(":").append(old);
  ::setenv("PYTHONPATH", path.c_str(), 1);
  std::vector<std::string> argv_s{SPINDLE_PYTHON_EXECUTABLE, "-m", "spindle.analyze"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  throw Error(std::string("cannot run ") + SPINDLE_PYTHON_EXECUTABLE + ": " + std::strerror(errno));
#else
  (void)args;
  throw Error(
      "this spindle was built without its Python module, which draws the report "
      "(configure with -DSPINDLE_PYTHON=ON; needs pybind11-dev, python3-numpy, python3-matplotlib)");
#endif
}

}  // namespace

Command addAnalyzeCommand(CLI::App& app) {
  CLI::App* sub =
      app.add_subcommand("analyze",
                         "Hybrid robot: write a PDF report (workspace, module maps, joint swings, payload). "
                         "Usage: spindle analyze MODEL [SUBMECHANISMS] [-o report.pdf]; see 'spindle analyze --help'");
  // Everything after `analyze`, --help included, belongs to the Python program.
  sub->set_help_flag();
  sub->allow_extras();
  sub->prefix_command();
  return {sub, [sub] {
            runPython(sub->remaining());
            return 0;
          }};
}

}  // namespace spindle::cli
