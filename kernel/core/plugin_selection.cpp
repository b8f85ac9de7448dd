#include "core/plugin_selection.hpp"

#include "core/config_file.hpp"
#include "core/plugin_defaults.hpp"

namespace skillforge::kernel {

std::string pluginGroupHelp(PluginKind kind, const std::string& purpose) {
  const char* fallback = defaultPluginName(kind);
  return purpose + ": { name = \"...\"; its settings }" + (fallback ? std::string(" (default: ") + fallback + ")" : "");
}

SelectedPlugin selectPlugin(PluginRegistry& registry, PluginKind kind, const Value& group) {
  const Value* name = group.find("name");
  if (!name) {
    if (const char* fallback = defaultPluginName(kind)) {
      Value named = group;
      named.set("name", Value(fallback));
      return selectPlugin(registry, kind, named);
    }
    throw InputError(group.where.describe() + ": '" + group.path + "' needs name = \"...\" (the " +
                     toString(kind) + " plugin to use; `skillforge plugins` lists them)");
  }
  if (!name->is(Value::Type::String))
    throw InputError(name->where.describe() + ": '" + name->path + "' must be a string");

  SelectedPlugin selected;
  selected.plugin = &registry.get(kind, *name);
  Settings rest = Value::group();
  rest.where = group.where;
  rest.path = group.path;
  for (const auto& [key, value] : group.members())
    if (key != "name") rest.members().emplace_back(key, value);
  selected.settings = applySchema(rest, *selected.plugin->info().schema, selected.plugin->label());
  return selected;
}

Value readSimulatorFile(const std::filesystem::path& file) {
  const Settings config = readConfigFile(file);
  const Value* group = config.find("simulator");
  if (!group || !group->is(Value::Type::Group))
    throw InputError(file.string() + ": --simulator needs a file with simulator = { name = \"...\"; ... }; "
                     "(e.g. configs/simulation/simspark.cfg)");
  return *group;
}

SelectedPlugin selectSimulator(PluginRegistry& registry, Value group, const std::optional<Value>& replacement) {
  if (replacement) group = *replacement;
  return selectPlugin(registry, PluginKind::Simulator, group);
}

}  // namespace skillforge::kernel
