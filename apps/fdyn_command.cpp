// `spindle fdyn MODEL --y ... --tau ...`: forward dynamics of a hybrid robot: the independent
// accelerations ydd (and qdd, udd) under actuator forces tau_u or independent-joint forces tau_y,
// by the method of --method (forward_dynamics.hpp).

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "hybrid_run.hpp"
#include "spindle/error.hpp"
#include "spindle/hybrid/forward_dynamics.hpp"

namespace spindle::cli {
namespace {

ForwardDynamicsMethod methodOption(const std::string& name) {
  try {
    return parseForwardDynamicsMethod(name);
  } catch (const Error&) {
    std::string valid;
    for (const std::string& m : forwardDynamicsMethodNames()) valid += (valid.empty() ? "" : ", ") + m;
    throw Error("", "--method", "method '" + name + "' is not available (available: " + valid + ")");
  }
}

}  // namespace

Command addFdynCommand(CLI::App& app) {
  auto cmd = std::make_shared<HybridCommand>();
  auto method = std::make_shared<std::string>("auto");
  auto chosen = std::make_shared<ForwardDynamicsMethod>(ForwardDynamicsMethod::Automatic);
  const std::vector<std::string> outputs{"ydd", "qdd", "udd"};
  cmd->variants = {
      {{{"y"}, {"yd", false}, {"tau_u"}},
       outputs,
       [chosen](const HybridModel& hm, HybridData& d, const InputValues& in) {
         forwardDynamics(hm, d, in.at("y"), in.at("yd"), in.at("tau_u"), *chosen);
       }},
      {{{"y"}, {"yd", false}, {"tau_y"}},
       outputs,
       [chosen](const HybridModel& hm, HybridData& d, const InputValues& in) {
         forwardDynamicsIndependent(hm, d, in.at("y"), in.at("yd"), in.at("tau_y"), *chosen);
       }},
  };
  // The method actually used (Automatic resolved for the model), so the output says which.
  cmd->facts = [chosen](const HybridModel& hm) {
    return std::vector<std::pair<std::string, std::string>>{
        {"method", forwardDynamicsMethodName(resolveForwardDynamicsMethod(hm, *chosen))}};
  };
  CLI::App* sub =
      app.add_subcommand("fdyn",
                         "Hybrid robot: forward dynamics, accelerations ydd (and qdd, udd) at (y, yd) under actuator "
                         "forces (--tau) or independent-joint forces (--tau-y)");
  addHybridModel(*sub, *cmd);
  const std::string list = kVectorFormat;
  addIndependentStateOptions(*sub, *cmd, /*accelerations=*/false);
  addVectorOption(*sub, *cmd, "tau_u", "--tau", "Actuator forces tau_u, p values [N, N m]" + list);
  addVectorOption(*sub, *cmd, "tau_y", "--tau-y", "Independent-joint forces tau_y, m values; instead of --tau" + list);
  sub->add_option("--method", *method,
                  "Forward-dynamics method: auto (direct for m < " + std::to_string(kEmbeddingFromDof) +
                      ", else embedding), direct (eq. 7.36), embedding (constraint embedding, O(n)), implicit "
                      "(spanning tree + cut-joint constraints, eq. 7.30)")
      ->capture_default_str();
  finishHybridCommand(*sub, *cmd);
  return {sub, [cmd, method, chosen] {
            *chosen = methodOption(*method);  // before the model is loaded: a typo should not wait for the loader
            return runHybridCommand(*cmd, std::cout);
          }};
}

}  // namespace spindle::cli
