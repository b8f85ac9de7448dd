// skillforge check CONFIG: reads the config and creates every plugin it names, running nothing.
// The config's kind follows from its keys: what only an optimization has (an algorithm, an
// objective, a budget, a benchmark problem), `domain` (plan), else a run.
#include <iostream>

#include "commands.hpp"
#include "core/config_file.hpp"
#include "experiment_options.hpp"
#include "optimization/optimize_job.hpp"
#include "optimization/run_job.hpp"
#include "planning/plan_execution.hpp"
#include "planning/plan_job.hpp"

namespace skillforge::cli {

void addCheckCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("check", "Check a config (optimize, run or plan) and load every plugin it names");
  auto config = std::make_shared<std::string>();
  auto simulator_file = std::make_shared<std::string>();
  cmd->add_option("CONFIG", *config, "the config file")->required();
  addSimulatorOption(*cmd, *simulator_file);
  cmd->callback([config, simulator_file, &exit_code] {
    kernel::PluginRegistry registry(kernel::PluginRegistry::defaultSearchPath());
    const std::optional<Value> simulator = simulatorReplacement(*simulator_file);
    const Settings given = kernel::readConfigFile(*config);
    const char* kind;
    bool optimize = false;
    for (const char* key : {"algorithm", "objective", "objectiveScript", "budget", "nMax", "problem"})
      optimize = optimize || given.find(key) != nullptr;
    if (optimize) {
      kernel::OptimizeOverrides overrides;
      overrides.experiment.simulator = simulator;
      kernel::OptimizeJob job(*config, registry, overrides);
      kind = "an optimize config";
    } else if (given.find("domain")) {
      kernel::PlanJob job(*config, registry);
      kind = "a plan config";
      // With an execution group, its simulator and every action's behaviour are checked too.
      if (given.find("execution")) {
        const kernel::PlanExecutor executor(job, registry, simulator);
        kind = "a plan config, executable";
      }
    } else {
      kernel::RunJob job(*config, registry, std::nullopt, {simulator, {}, {}});
      kind = "a run config";
    }
    std::cout << *config << ": ok (" << kind << ")\n";
    exit_code = 0;
  });
}

}  // namespace skillforge::cli
