// A config group that selects a plugin by name and holds its settings:
//   algorithm = { name = "ga"; popSize = 40; };
#pragma once

#include <string>

#include "plugin_registry.hpp"
#include "skillforge/settings.hpp"

namespace skillforge::kernel {

struct SelectedPlugin {
  const PluginLibrary* plugin = nullptr;
  Settings settings;  // the group less `name`, checked against the plugin's schema, defaults filled
};

// Throws InputError for a missing or unknown name and for settings the plugin does not accept.
SelectedPlugin selectPlugin(PluginRegistry& registry, PluginKind kind, const Value& group);

// A `simulator = { ... }` group: the embedded Simbody simulator when it names none.
SelectedPlugin selectSimulator(PluginRegistry& registry, Value group);

}  // namespace skillforge::kernel
