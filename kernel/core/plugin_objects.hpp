// Making objects from plugins. What the kernel gets back is a kernel-side wrapper that
//  - keeps the plugin's library loaded for as long as the object lives, and
//  - turns any exception escaping a call into the plugin into an error that names the plugin,
//    and checks the plugin kept its side of the interface (a candidate of the right size,
//    inside the bounds; one evaluation per candidate).
#pragma once

#include <memory>

#include "core/plugin_library.hpp"
#include "skillforge/executor.hpp"
#include "skillforge/objective.hpp"
#include "skillforge/optimizer.hpp"
#include "skillforge/search.hpp"
#include "skillforge/simulator.hpp"
#include "skillforge/skill.hpp"

namespace skillforge::kernel {

// Each throws InputError (bad settings) or RuntimeError (anything else) naming the plugin.
std::unique_ptr<Optimizer> makeOptimizer(const PluginLibrary& plugin, const OptimizerContext& context);
std::unique_ptr<Executor> makeExecutor(const PluginLibrary& plugin, const ExecutorContext& context);
// The skills it builds also keep the library loaded and name the plugin in their errors.
std::unique_ptr<SkillModel> makeSkillModel(const PluginLibrary& plugin, const SkillModelContext& context);
std::unique_ptr<Simulator> makeSimulator(const PluginLibrary& plugin, const SimulatorContext& context);
// Checks a simulator's settings before any work: with the plugin's checkSettings() when it has
// one (no world is built, no server started), else by building an instance and dropping it.
void checkSimulator(const PluginLibrary& plugin, const SimulatorContext& context);
std::unique_ptr<SearchMethod> makeSearchMethod(const PluginLibrary& plugin, const SearchMethodContext& context);
// Its score() must be finite, or the error names the plugin.
std::unique_ptr<skillforge::Objective> makeObjective(const PluginLibrary& plugin, const ObjectiveContext& context);

}  // namespace skillforge::kernel
