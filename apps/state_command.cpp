// `spindle state MODEL --y ...` or `--u ...`: the system state of a hybrid robot (book Alg. 7.3)
// from its independent joints, or from its actuators by the modules' forward kinematics.

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "hybrid_run.hpp"
#include "spindle/hybrid/algorithms.hpp"

namespace spindle::cli {

Command addStateCommand(CLI::App& app) {
  auto cmd = std::make_shared<HybridCommand>();
  // Both directions print the whole state, so that their outputs compare column by column.
  const std::vector<std::string> all{"y", "yd", "ydd", "q", "qd", "qdd", "u", "ud", "udd"};
  cmd->variants = {
      {{{"y"}, {"yd", false}, {"ydd", false}},
       all,
       [](const HybridModel& hm, HybridData& d, const InputValues& in) {
         systemState(hm, d, in.at("y"), in.at("yd"), in.at("ydd"));
       }},
      {{{"u"}, {"ud", false}, {"udd", false}},
       all,
       [](const HybridModel& hm, HybridData& d, const InputValues& in) {
         forwardSystemState(hm, d, in.at("u"), in.at("ud"), in.at("udd"));
       }},
  };
  CLI::App* sub =
      app.add_subcommand("state",
                         "Hybrid robot: system state (y, q, u and their derivatives) from the independent joints (--y) "
                         "or from the actuators (--u)");
  addHybridModel(*sub, *cmd);
  const std::string list = kVectorFormat;
  addIndependentStateOptions(*sub, *cmd, /*accelerations=*/true);
  addVectorOption(
      *sub, *cmd, "u", "--u",
      "Actuator positions, p values; instead of --y (a free-flyer base stays at rest at the origin)" + list);
  addVectorOption(*sub, *cmd, "ud", "--ud", "Actuator velocities, p values (default: zeros)" + list);
  addVectorOption(*sub, *cmd, "udd", "--udd", "Actuator accelerations, p values (default: zeros)" + list);
  finishHybridCommand(*sub, *cmd);
  return {sub, [cmd] { return runHybridCommand(*cmd, std::cout); }};
}

}  // namespace spindle::cli
