// A config group that selects a plugin by name and holds its settings:
//   algorithm = { name = "ga"; popSize = 40; };
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/plugin_registry.hpp"
#include "skillforge/settings.hpp"

namespace skillforge::kernel {

struct SelectedPlugin {
  const PluginLibrary* plugin = nullptr;
  Settings settings;  // the group less `name`, checked against the plugin's schema, defaults filled
};

// How a schema describes a group that selects a plugin of `kind`, for `purpose` ("the
// simulator"): "the simulator: { name = \"...\"; its settings } (default: simbody)".
std::string pluginGroupHelp(PluginKind kind, const std::string& purpose);

// A group without `name` selects the kind's default (core/plugin_defaults.hpp), if it has one.
// Throws InputError for a missing or unknown name and for settings the plugin does not accept.
SelectedPlugin selectPlugin(PluginRegistry& registry, PluginKind kind, const Value& group);

// `--simulator FILE`: the `simulator = { ... }` group of FILE, which takes the place of a
// config's. Throws InputError when FILE cannot be read or has no such group.
Value readSimulatorFile(const std::filesystem::path& file);

// A `simulator = { ... }` group (the default simulator when it names none); `replacement` (from
// --simulator FILE) instead of it when given.
SelectedPlugin selectSimulator(PluginRegistry& registry, Value group,
                               const std::optional<Value>& replacement = std::nullopt);

}  // namespace skillforge::kernel
