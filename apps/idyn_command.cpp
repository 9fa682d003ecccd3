// `spindle idyn MODEL --y ...`: inverse dynamics of a hybrid robot (book Alg. 7.4/7.5): the
// actuator forces tau_u, the independent-joint forces tau_y and the spanning-tree forces tau.

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "hybrid_run.hpp"
#include "spindle/hybrid/algorithms.hpp"

namespace spindle::cli {

Command addIdynCommand(CLI::App& app) {
  auto cmd = std::make_shared<HybridCommand>();
  cmd->variants = {{{{"y"}, {"yd", false}, {"ydd", false}},
                    {"tau_u", "tau_y", "tau"},
                    [](const HybridModel& hm, HybridData& d, const InputValues& in) {
                      inverseDynamics(hm, d, in.at("y"), in.at("yd"), in.at("ydd"));
                    }}};
  CLI::App* sub =
      app.add_subcommand("idyn",
                         "Hybrid robot: inverse dynamics, actuator forces tau_u, independent-joint forces tau_y and "
                         "spanning-tree forces tau at (y, yd, ydd)");
  addHybridModel(*sub, *cmd);
  addIndependentStateOptions(*sub, *cmd, /*accelerations=*/true);
  finishHybridCommand(*sub, *cmd);
  return {sub, [cmd] { return runHybridCommand(*cmd, std::cout); }};
}

}  // namespace spindle::cli
