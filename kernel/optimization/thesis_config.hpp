// The thesis's optimization config keys (§3.3.4), flat at the top level, read into SkillForge's
// groups, so a config written the thesis's way runs as it is:
//   behavior, type                  -> behaviour = { file; model }
//   numExp, waitBefore, waitAfter, useGyroStabilization, beamBall -> experiment = { ... }
//   nMax                            -> budget = { iterations }
//   numThread                       -> executor = { name = "threads"; threads } (1: the default executor)
//   algorithm = "hcr" (a string)    -> algorithm = { name = "hcr" }
//   objectiveScript = "f.lua"       -> objective = { name = "lua"; script = "f.lua" }
//   objective = "sideKick" (forwardKick, distanceKick) -> objective = { name = "side_kick" } (...)
//   objectiveTarget                 -> objective = { target }, when its plugin takes one
//   minChange, maxChange, minChangeDelta, maxChangeDelta, and any key the algorithm's plugin
//   takes (popSize, nElite, pMutate, pCrossover, temperature, cool, saRestart, listsize, ...)
//                                   -> algorithm = { ... }
//   any key the behaviour's skill model takes (slots, joints, symmetry, ...) -> behaviour
//   serverRestartTime               -> simulator, when its plugin takes it (one that runs a server);
//                                      ignored otherwise: there is no server to restart
// A key given both ways is an error naming both lines.
#pragma once

#include <filesystem>

#include "core/plugin_registry.hpp"
#include "skillforge/settings.hpp"

namespace skillforge::kernel {

// `known` are the top-level keys the job itself takes (left where they are).
Settings readThesisKeys(const Settings& config, PluginRegistry& registry, const SettingsSchema& known);

// Reads a config file, registers the plugin files it lists (the thesis keys are read against the
// plugins' schemas), and reads its thesis keys. Not yet checked against `known`.
Settings readJobConfig(const std::filesystem::path& file, PluginRegistry& registry, const SettingsSchema& known);

}  // namespace skillforge::kernel
