// What an optimization run's results depend on, recorded in its run directory (inputs.json) so
// that `optimize --resume` continues only the run it was started as: every setting of the config
// as read (includes resolved, defaults filled), the command line's overrides, the content of
// every file a setting names (behaviours, Lua scripts, lead-ins), the plugins loaded and their
// versions, and the seed. A resume with anything different is refused, naming what changed: a
// journal replayed under other inputs would finish a run that is neither the old one nor a new one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "core/plugin_registry.hpp"
#include "experiment/experiment_setup.hpp"
#include "skillforge/settings.hpp"

namespace skillforge::kernel {

// What (a setting's dotted path, "plugin ...", "seed", "--simulator ...") -> its value, or a
// file's content hash.
using RunInputs = std::map<std::string, std::string>;

RunInputs runInputs(const Settings& config, const ExperimentOverrides& overrides, std::uint64_t seed,
                    const PluginRegistry& registry);

// Writes run_dir/inputs.json. Throws InputError when it cannot.
void writeRunInputs(const std::filesystem::path& run_dir, const RunInputs& inputs);

// Compares `now` with run_dir/inputs.json. Throws InputError naming inputs.json and what changed
// ("experiment.numExp: 10 -> 5; behaviour.file's content changed"). Returns false when the run
// has no inputs.json (a run of an older SkillForge): nothing to check against. Keys that begin
// with `free_prefix` (non-empty) may differ: "budget." when --budget gives the budget.
bool checkRunInputs(const std::filesystem::path& run_dir, const RunInputs& now, const std::string& free_prefix = "");

}  // namespace skillforge::kernel
