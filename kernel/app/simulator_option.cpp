#include "simulator_option.hpp"

#include "plugin_selection.hpp"

namespace skillforge::cli {

CLI::Option* addSimulatorOption(CLI::App& command, std::string& file) {
  return command.add_option("--simulator", file,
                            "a config file whose simulator = { ... } replaces the config's "
                            "(e.g. configs/simulation/simspark.cfg: the official server)");
}

std::optional<Value> simulatorReplacement(const std::string& file) {
  if (file.empty()) return std::nullopt;
  return kernel::readSimulatorFile(file);
}

}  // namespace skillforge::cli
