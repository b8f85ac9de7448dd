// The `skillforge` subcommands. Each returns the process exit code; errors propagate as
// InputError (exit 2) or any other exception (exit 1), reported by main().
#pragma once

#include <CLI/CLI.hpp>

namespace skillforge::cli {

void addPluginsCommand(CLI::App& app, int& exit_code);
void addCheckCommand(CLI::App& app, int& exit_code);
void addOptimizeCommand(CLI::App& app, int& exit_code);
void addRunCommand(CLI::App& app, int& exit_code);
void addPlanCommand(CLI::App& app, int& exit_code);
void addFidelityCommand(CLI::App& app, int& exit_code);
void addViewCommand(CLI::App& app, int& exit_code);
void addCalibrateCommand(CLI::App& app, int& exit_code);
void addCompareCommand(CLI::App& app, int& exit_code);

}  // namespace skillforge::cli
