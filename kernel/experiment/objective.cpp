#include "experiment/objective.hpp"

#include "core/plugin_objects.hpp"
#include "core/plugin_selection.hpp"

namespace skillforge::kernel {

ObjectiveFactory objectiveFromConfig(const Settings& config, PluginRegistry& registry) {
  const Value& group = config.at("objective");
  if (!group.find("name"))
    throw InputError(config.where.describe() + ": a behaviour optimization needs an objective: objective = \"side_kick\"; "
                     "or objective = { name = \"lua\"; script = \"file.lua\"; } (skillforge plugins lists the objectives; "
                     "the thesis's objectiveScript = \"file.lua\" works too)");
  const SelectedPlugin plugin = selectPlugin(registry, PluginKind::Objective, group);
  ObjectiveFactory factory = [plugin] { return makeObjective(*plugin.plugin, ObjectiveContext{plugin.settings}); };
  factory();  // fails now, before any work, for a script that does not load
  return factory;
}

}  // namespace skillforge::kernel
