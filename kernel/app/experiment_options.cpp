#include "experiment_options.hpp"

#include <cerrno>
#include <cstdlib>

#include "core/plugin_selection.hpp"

namespace skillforge::cli {

CLI::Option* addSimulatorOption(CLI::App& command, std::string& file) {
  return command.add_option("--simulator", file,
                            "a config file whose simulator = { ... } replaces the config's "
                            "(e.g. configs/simulation/simspark.cfg: the official server)");
}

CLI::Option* addSimulatorsOption(CLI::App& command, std::vector<std::string>& files) {
  // One value per occurrence, so `--simulator FILE CONFIG` does not take CONFIG for a second file.
  return command
      .add_option("--simulator", files,
                  "a config file whose simulator = { ... } is compared with the config's; given twice, the "
                  "first file's simulator is compared with the second's (e.g. configs/simulation/simspark.cfg)")
      ->allow_extra_args(false);
}

std::optional<Value> simulatorReplacement(const std::string& file) {
  if (file.empty()) return std::nullopt;
  return kernel::readSimulatorFile(file);
}

CLI::Option* addBehaviourOption(CLI::App& command, std::string& file, const std::string& what) {
  return command.add_option("--behaviour", file, what + " instead of the config's behaviour file "
                                                        "(e.g. a previous run's best.xml); the config's skill model settings stay");
}

std::optional<std::filesystem::path> behaviourReplacement(const std::string& file) {
  if (file.empty()) return std::nullopt;
  return std::filesystem::path(file);
}

// A seed is a whole number from 0 to 2^64 - 1, written as such: CLI11 would take "-1" as
// 18446744073709551615 and a longer number as the largest, without a word.
CLI::Option* addSeedOption(CLI::App& command, std::optional<std::uint64_t>& seed, const std::string& help) {
  return command.add_option_function<std::string>(
      "--seed",
      [&seed](const std::string& text) {
        errno = 0;
        char* end = nullptr;
        const unsigned long long n = std::strtoull(text.c_str(), &end, 10);
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || errno == ERANGE)
          throw InputError("--seed " + text + ": a seed is a whole number from 0 to 18446744073709551615");
        seed = static_cast<std::uint64_t>(n);
      },
      help);
}

}  // namespace skillforge::cli
