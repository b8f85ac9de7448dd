// The one place the kernel names plugins: the plugin a config gets when its group names none,
// and the executor the thesis's numThread asks for. Anything else about a plugin (its keys,
// their defaults) is in the plugin's own schema.
#pragma once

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

}  // namespace skillforge::kernel
