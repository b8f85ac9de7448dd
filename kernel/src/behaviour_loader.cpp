#include "behaviour_loader.hpp"

#include "behaviour_file.hpp"
#include "plugin_objects.hpp"

namespace skillforge::kernel {

LoadedBehaviour loadBehaviour(PluginRegistry& registry, const std::filesystem::path& file, const Value& where) {
  Value selection = Value::group();
  selection.where = where.where;
  selection.path = where.path;
  Value name(skillPluginForBehaviour(file));
  name.where = where.where;
  name.path = where.path + ".model";
  selection.set("name", name);
  LoadedBehaviour out;
  out.file = file;
  out.plugin = selectPlugin(registry, PluginKind::SkillModel, selection);
  const std::string path = file.string();
  out.model = makeSkillModel(*out.plugin.plugin, SkillModelContext{out.plugin.settings, path});
  return out;
}

}  // namespace skillforge::kernel
