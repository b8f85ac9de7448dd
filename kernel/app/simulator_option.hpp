// `--simulator FILE`, the same on every command that runs a simulator: FILE's `simulator` group
// replaces the config's, so any shipped config runs on another simulator (the official server)
// without being copied.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "skillforge/settings.hpp"

namespace skillforge::cli {

// Adds the option to `command`; `file` receives its value.
CLI::Option* addSimulatorOption(CLI::App& command, std::string& file);

// `--simulator FILE [--simulator FILE2]` (compare): each occurrence one file, in `files`.
CLI::Option* addSimulatorsOption(CLI::App& command, std::vector<std::string>& files);

// FILE's simulator group, or nothing when no FILE was given. Throws InputError (exit 2) when FILE
// cannot be read or has no simulator group.
std::optional<Value> simulatorReplacement(const std::string& file);

}  // namespace skillforge::cli
