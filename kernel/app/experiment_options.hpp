// The options that replace part of a config's experiment, the same on every command, so a shipped
// config serves without a copy:
//   --simulator FILE   FILE's `simulator` group replaces the config's (the official server, say);
//   --behaviour FILE   FILE replaces the config's behaviour file (a previous stage's best.xml);
//   --seed N           N replaces the config's seed.
#pragma once

#include <cstdint>
#include <filesystem>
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

// Adds --behaviour to `command`; `what` says what it does there (run it, start from it).
CLI::Option* addBehaviourOption(CLI::App& command, std::string& file, const std::string& what);

// The behaviour file given, or nothing.
std::optional<std::filesystem::path> behaviourReplacement(const std::string& file);

// Adds --seed to `command`: `seed` receives N, and stays empty when it is not given.
CLI::Option* addSeedOption(CLI::App& command, std::optional<std::uint64_t>& seed,
                           const std::string& help = "override the config's seed");

}  // namespace skillforge::cli
