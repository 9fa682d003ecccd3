#include "cli_runner.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

namespace spindle::test {
namespace {

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) {
    if (c == '\'')
      q.append("'\\''");
    else
      q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

CliResult runCli(const std::vector<std::string>& args) {
  // popen gives only stdout; stderr goes to a file unique to this process and call.
  static std::atomic<int> counter{0};
  std::string err_path = ::testing::TempDir();
  err_path.append("spindle_cli_stderr_").append(std::to_string(::getpid()));
  err_path.append("_").append(std::to_string(counter++)).append(".txt");
  std::string cmd = shellQuote(SPINDLE_CLI_EXE);
  for (const std::string& a : args) cmd.append(" ").append(shellQuote(a));
  cmd.append(" 2>").append(shellQuote(err_path));

  CliResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) throw std::runtime_error("popen failed for: " + cmd);
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int ws = ::pclose(pipe);
  if (ws == -1) throw std::runtime_error("pclose failed for: " + cmd);
  if (WIFEXITED(ws))
    r.status = WEXITSTATUS(ws);
  else if (WIFSIGNALED(ws))
    r.status = -WTERMSIG(ws);
  r.err = readFile(err_path);
  std::remove(err_path.c_str());
  return r;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

std::string joinNumbers(const std::vector<double>& x) {
  std::string s;
  char buf[32];
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", x[i]);
    if (i > 0) s += ',';
    s += buf;
  }
  return s;
}

}  // namespace spindle::test
