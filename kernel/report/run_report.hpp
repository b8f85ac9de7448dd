// report.html in an optimization's run directory: the summary, the fitness curve, and the initial
// and the best behaviour's experiment replayed side by side (their replays are written beside it
// as initial.replay.json and best.replay.json, for `skillforge view --strip`).
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/replay.hpp"

namespace skillforge::kernel {

// Reads summary.json and fitness.svg from the run directory. Throws InputError when a file
// cannot be written or the viewer is missing (with replays to show).
void writeRunReport(const std::filesystem::path& run_dir, const std::vector<Replay>& replays);

}  // namespace skillforge::kernel
