#include "experiment/behaviour_loader.hpp"

#include "core/plugin_objects.hpp"
#include "experiment/behaviour_file.hpp"

namespace skillforge::kernel {

SelectedPlugin selectSkillModel(PluginRegistry& registry, const Value& group, const std::filesystem::path& file) {
  Value selection = Value::group();
  selection.where = group.where;
  selection.path = group.path;
  const Value* model = group.find("model");
  Value name = model ? *model : Value(skillPluginForBehaviour(file, registry.namesOf(PluginKind::SkillModel)));
  if (!model) name.where = group.at("file").where, name.path = group.path + ".model";
  selection.set("name", name);
  for (const auto& [key, value] : group.members())
    if (key != "file" && key != "model") selection.members().emplace_back(key, value);
  return selectPlugin(registry, PluginKind::SkillModel, selection);
}

LoadedBehaviour loadBehaviour(PluginRegistry& registry, const std::filesystem::path& file, const Value& where) {
  Value group = Value::group();
  group.where = where.where;
  group.path = where.path;
  Value file_value(file.string());
  file_value.where = where.where;
  group.set("file", file_value);
  LoadedBehaviour out;
  out.file = file;
  out.plugin = selectSkillModel(registry, group, file);
  const std::string path = file.string();
  out.model = makeSkillModel(*out.plugin.plugin, SkillModelContext{out.plugin.settings, path});
  return out;
}

}  // namespace skillforge::kernel
