// `spindle fdyn MODEL --y ... --tau ...`: forward dynamics of a hybrid robot: the independent
// accelerations ydd (and qdd, udd) under actuator forces tau_u or independent-joint forces tau_y.

#include <algorithm>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "hybrid_run.hpp"
#include "spindle/error.hpp"
#include "spindle/hybrid/algorithms.hpp"

namespace spindle::cli {
namespace {

// The forward-dynamics methods; a later issue adds more than the direct one (eq. 7.36).
const std::vector<std::string> kMethods{"direct"};

void checkMethod(const std::string& method) {
  if (std::find(kMethods.begin(), kMethods.end(), method) != kMethods.end()) return;
  std::string available;
  for (const std::string& m : kMethods) available += (available.empty() ? "" : ", ") + m;
  throw Error("", "--method", "method '" + method + "' is not available (available: " + available + ")");
}

}  // namespace

Command addFdynCommand(CLI::App& app) {
  auto cmd = std::make_shared<HybridCommand>();
  auto method = std::make_shared<std::string>("direct");
  const std::vector<std::string> outputs{"ydd", "qdd", "udd"};
  cmd->variants = {
      {{{"y"}, {"yd", false}, {"tau_u"}},
       outputs,
       [](const HybridModel& hm, HybridData& d, const InputValues& in) {
         forwardDynamics(hm, d, in.at("y"), in.at("yd"), in.at("tau_u"));
       }},
      {{{"y"}, {"yd", false}, {"tau_y"}},
       outputs,
       [](const HybridModel& hm, HybridData& d, const InputValues& in) {
         forwardDynamicsIndependent(hm, d, in.at("y"), in.at("yd"), in.at("tau_y"));
       }},
  };
  CLI::App* sub = app.add_subcommand(
      "fdyn", "Hybrid robot: forward dynamics, accelerations ydd (and qdd, udd) at (y, yd) under actuator "
              "forces (--tau) or independent-joint forces (--tau-y)");
  addHybridModel(*sub, *cmd);
  const std::string list = kVectorFormat;
  addIndependentStateOptions(*sub, *cmd, /*accelerations=*/false);
  addVectorOption(*sub, *cmd, "tau_u", "--tau", "Actuator forces tau_u, p values [N, N m]" + list);
  addVectorOption(*sub, *cmd, "tau_y", "--tau-y", "Independent-joint forces tau_y, m values; instead of --tau" + list);
  sub->add_option("--method", *method, "Forward-dynamics method (available: direct, eq. 7.36)")->capture_default_str();
  finishHybridCommand(*sub, *cmd);
  return {sub, [cmd, method] {
    checkMethod(*method);  // before the model is loaded: a typo should not wait for the loader
    return runHybridCommand(*cmd, std::cout);
  }};
}

}  // namespace spindle::cli
