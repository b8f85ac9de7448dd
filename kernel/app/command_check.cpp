// skillforge check CONFIG: reads the config and creates every plugin it names, running nothing.
#include <iostream>

#include "commands.hpp"
#include "optimize_job.hpp"

namespace skillforge::cli {

void addCheckCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("check", "Check a config and load every plugin it names; exit 0 or a clear error");
  auto config = std::make_shared<std::string>();
  cmd->add_option("CONFIG", *config, "the config file")->required();
  cmd->callback([config, &exit_code] {
    kernel::PluginRegistry registry(kernel::PluginRegistry::defaultSearchPath());
    kernel::OptimizeJob job(*config, registry, {});
    std::cout << *config << ": ok\n";
    exit_code = 0;
  });
}

}  // namespace skillforge::cli
