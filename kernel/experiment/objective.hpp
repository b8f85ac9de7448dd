// Scoring an experiment (thesis §3.3.3): a fitness, higher is better, by an objective plugin:
// `lua` (a script), the thesis's `side_kick`, `forward_kick`, `distance_kick`, or any other.
//   objective = { name = "lua"; script = "objectives/side_kick.lua"; };
//   objective = "side_kick";  |  { name = "distance_kick"; target = 5.0; }
// The thesis's objectiveScript, objective = "sideKick" and objectiveTarget are read into these
// by optimization/thesis_config.cpp.
#pragma once

#include <functional>
#include <memory>

#include "core/plugin_registry.hpp"
#include "skillforge/objective.hpp"
#include "skillforge/settings.hpp"

namespace skillforge::kernel {

// Makes one objective per worker (a Lua state is not shared between threads). Each call into it
// is checked and names the plugin (core/plugin_objects.hpp).
using ObjectiveFactory = std::function<std::unique_ptr<Objective>()>;

// The config's `objective` group, { name = ...; its settings }, as a factory of its plugin.
// Throws InputError naming file:line. The factory is tried once here, so a script with a syntax
// error fails before any work.
ObjectiveFactory objectiveFromConfig(const Settings& config, PluginRegistry& registry);

}  // namespace skillforge::kernel
