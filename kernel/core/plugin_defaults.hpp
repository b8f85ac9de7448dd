// The one place the kernel names plugins: the plugin a config gets when its group names none,
// the executor the thesis's numThread asks for, and the objectives of the thesis's keys.
// Anything else about a plugin (its keys, their defaults) is in the plugin's own schema.
#pragma once

#include <string>

#include "skillforge/plugin.hpp"

namespace skillforge::kernel {

// The plugin of `kind` that a group without `name` selects; nullptr where the config must name
// one (an optimizer, an objective: no choice of them is neutral; a skill model follows from the
// behaviour file).
inline const char* defaultPluginName(PluginKind kind) {
  switch (kind) {
    case PluginKind::Simulator: return "simbody";   // the embedded simulator: no server to run
    case PluginKind::Executor: return "serial";     // one evaluation at a time unless asked
    case PluginKind::SearchMethod: return "astar";  // the thesis's planner: optimal plans
    default: return nullptr;
  }
}

// The thesis's numThread > 1 (optimization/thesis_config.cpp): this executor, with numThread as
// its setting `threads`.
inline constexpr const char* kThreadPoolExecutor = "threads";
inline constexpr const char* kThreadPoolSizeKey = "threads";

// The thesis's objectiveScript = "f.lua" (optimization/thesis_config.cpp): this objective, with
// the file as its setting `script`.
inline constexpr const char* kScriptObjective = "lua";
inline constexpr const char* kScriptObjectiveKey = "script";

// The objective plugin of one of the thesis's objective names (objective = "sideKick"), or
// nullptr for any other name.
inline const char* thesisObjectivePlugin(const std::string& thesis_name) {
  if (thesis_name == "sideKick") return "side_kick";        // eq. 3.1
  if (thesis_name == "forwardKick") return "forward_kick";  // eq. 3.3
  if (thesis_name == "distanceKick") return "distance_kick";  // eq. 3.4, with objectiveTarget as its `target`
  return nullptr;
}

}  // namespace skillforge::kernel
