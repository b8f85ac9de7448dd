#include "optimization/thesis_config.hpp"

#include <algorithm>

#include "core/config_file.hpp"
#include "core/nearest_name.hpp"
#include "core/plugin_defaults.hpp"
#include "experiment/behaviour_file.hpp"

namespace skillforge::kernel {
namespace {

// Removes `key` from the group and returns it (or nothing).
std::optional<Value> take(Settings& group, const std::string& key) {
  auto& members = group.members();
  const auto it = std::find_if(members.begin(), members.end(), [&](const auto& m) { return m.first == key; });
  if (it == members.end()) return std::nullopt;
  Value value = std::move(it->second);
  members.erase(it);
  return value;
}

// The group `name` of the config, made if absent (a string `algorithm` becomes { name = ... }).
Value& groupOf(Settings& config, const std::string& name) {
  for (auto& [key, value] : config.members())
    if (key == name) {
      if (!value.is(Value::Type::Group)) {
        Value group = Value::group();
        group.where = value.where;
        group.path = name;
        Value inner = value;
        inner.path = name + ".name";
        group.set("name", inner);
        value = group;
      }
      return value;
    }
  Value group = Value::group();
  group.where = config.where;
  group.path = name;
  config.set(name, group);
  return groupOf(config, name);
}

void moveInto(Settings& config, const std::string& key, const std::string& group, const std::string& as) {
  std::optional<Value> value = take(config, key);
  if (!value) return;
  Value& target = groupOf(config, group);
  if (const Value* existing = target.find(as))
    throw InputError(value->where.describe() + ": '" + key + "' is also given as '" + group + "." + as + "' at " +
                     existing->where.describe() + "; give it once");
  value->path = group + "." + as;
  target.set(as, std::move(*value));
}

bool inSchema(const SettingsSchema& schema, const std::string& key) {
  return std::any_of(schema.begin(), schema.end(), [&](const SettingSpec& s) { return s.key == key; });
}

// Whether the plugin of `kind` that `group` selects takes `key`. An unknown name (or none, for a
// kind without a default) answers no: selecting the plugin then says what is wrong with it.
bool pluginTakes(PluginRegistry& registry, PluginKind kind, const Value& group, const std::string& key) {
  const Value* given = group.find("name");
  if (given && !given->is(Value::Type::String)) return false;
  if (!given && !defaultPluginName(kind)) return false;
  const Value name = given ? *given : Value(defaultPluginName(kind));
  const std::vector<std::string> known = registry.namesOf(kind);
  if (std::find(known.begin(), known.end(), name.asString()) == known.end()) return false;
  return inSchema(*registry.get(kind, name).info().schema, key);
}

// The thesis's objectives: objectiveScript = "f.lua" -> objective = { name = "lua"; script = "f.lua"; };
// objective = "sideKick" -> { name = "side_kick"; }; objectiveTarget -> the objective's `target`,
// when its plugin takes one (ignored otherwise, as the thesis did).
void readThesisObjective(Settings& config, PluginRegistry& registry) {
  std::optional<Value> script = take(config, "objectiveScript");
  if (script && !script->asString().empty()) {
    if (const Value* objective = config.find("objective"))
      throw InputError(objective->where.describe() + ": give 'objective' or 'objectiveScript' (at " +
                       script->where.describe() + "), not both");
    Value objective = Value::group();
    objective.where = script->where;
    objective.path = "objective";
    Value name(kScriptObjective);
    name.where = script->where;
    name.path = "objective.name";
    objective.set("name", name);
    script->path = std::string("objective.") + kScriptObjectiveKey;
    objective.set(kScriptObjectiveKey, std::move(*script));
    config.set("objective", std::move(objective));
  }
  if (!config.find("objective")) return;
  Value& objective = groupOf(config, "objective");  // "side_kick" becomes { name = "side_kick"; }
  for (auto& [key, name] : objective.members())
    if (key == "name" && name.is(Value::Type::String))
      if (const char* plugin = thesisObjectivePlugin(name.asString())) {
        Value renamed(plugin);
        renamed.where = name.where;
        renamed.path = name.path;
        name = std::move(renamed);
      }
  if (config.find("objectiveTarget") && pluginTakes(registry, PluginKind::Objective, objective, "target"))
    moveInto(config, "objectiveTarget", "objective", "target");
  else
    take(config, "objectiveTarget");
}

}  // namespace

Settings readThesisKeys(const Settings& given, PluginRegistry& registry, const SettingsSchema& known) {
  Settings config = given;
  if (const Value* behavior = config.find("behavior"); behavior && behavior->is(Value::Type::String))
    moveInto(config, "behavior", "behaviour", "file");
  if (std::optional<Value> type = take(config, "type")) {
    std::string model = type->asString();
    if (model.size() > 8 && model.compare(model.size() - 8, 8, "Behavior") == 0) model.resize(model.size() - 8);
    std::transform(model.begin(), model.end(), model.begin(), [](unsigned char c) { return std::tolower(c); });
    Value named(model);
    named.where = type->where;
    named.path = "behaviour.model";
    Value& behaviour = groupOf(config, "behaviour");
    if (!behaviour.find("model")) behaviour.set("model", named);
  }
  for (const char* key : {"numExp", "waitBefore", "waitAfter", "useGyroStabilization", "beamBall", "beamAgent"})
    moveInto(config, key, "experiment", key);
  moveInto(config, "nMax", "budget", "iterations");
  if (std::optional<Value> threads = take(config, "numThread")) {
    if (config.find("executor"))
      throw InputError(threads->where.describe() + ": give 'numThread' or 'executor', not both");
    Value& executor = groupOf(config, "executor");
    executor.set("name", Value(threads->asInt() > 1 ? kThreadPoolExecutor : defaultPluginName(PluginKind::Executor)));
    if (threads->asInt() > 1) {
      threads->path = std::string("executor.") + kThreadPoolSizeKey;
      executor.set(kThreadPoolSizeKey, *threads);
    }
  }
  // The thesis restarted its SimSpark server now and then: the key goes to a simulator that runs
  // a server (its schema takes it), and means nothing to one that has none.
  if (std::optional<Value> restart = take(config, "serverRestartTime")) {
    const Value* simulator = config.find("simulator");
    if (simulator && simulator->is(Value::Type::Group) && !simulator->find("serverRestartTime") &&
        pluginTakes(registry, PluginKind::Simulator, *simulator, "serverRestartTime")) {
      restart->path = "simulator.serverRestartTime";
      groupOf(config, "simulator").set("serverRestartTime", *restart);
    }
  }
  if (const Value* algorithm = config.find("algorithm");
      algorithm && !algorithm->is(Value::Type::String) && !algorithm->is(Value::Type::Group))
    throw InputError(algorithm->where.describe() + ": 'algorithm' names an optimizer plugin: algorithm = \"cmaes\"; or "
                     "algorithm = { name = \"cmaes\"; <its settings> }; (skillforge plugins lists them)");
  if (config.find("algorithm")) groupOf(config, "algorithm");  // a string name becomes a group
  readThesisObjective(config, registry);

  // The rest: a key the algorithm or the skill model takes goes to it.
  SettingsSchema algorithm_schema, skill_schema;
  if (const Value* algorithm = config.find("algorithm"))
    if (const Value* name = algorithm->find("name"); name && name->is(Value::Type::String))
      algorithm_schema = *registry.get(PluginKind::Optimizer, *name).info().schema;
  if (const Value* behaviour = config.find("behaviour")) {
    const Value* model = behaviour->find("model");
    const Value* file = behaviour->find("file");
    if (model && model->is(Value::Type::String)) {
      skill_schema = *registry.get(PluginKind::SkillModel, *model).info().schema;
    } else if (file && file->is(Value::Type::String)) {
      Value name(skillPluginForBehaviour(resolveConfigPath(*file), registry.namesOf(PluginKind::SkillModel)));
      name.where = file->where;
      skill_schema = *registry.get(PluginKind::SkillModel, name).info().schema;
    }
  }
  // The thesis's change ranges given at the top level, as the thesis wrote them, ask for the
  // thesis's algorithm: its neighbourhood and fixed steps (the plugins' `thesis` setting), where
  // the plugins' defaults are scaled, adaptive searches.
  if (inSchema(algorithm_schema, "thesis") && !config.at("algorithm").find("thesis"))
    for (const char* key : {"minChange", "maxChange", "minChangeDelta", "maxChangeDelta"})
      if (const Value* range = config.find(key)) {
        Value thesis(true);
        thesis.where = range->where;
        thesis.path = "algorithm.thesis";
        groupOf(config, "algorithm").set("thesis", thesis);
        break;
      }
  std::vector<std::string> keys;
  for (const auto& [key, value] : config.members()) keys.push_back(key);
  for (const std::string& key : keys) {
    if (inSchema(known, key)) continue;
    if (inSchema(algorithm_schema, key)) moveInto(config, key, "algorithm", key);
    else if (inSchema(skill_schema, key)) moveInto(config, key, "behaviour", key);
    else {
      // Not a key of the job's: a typo of one of the algorithm's or the skill model's, which a
      // thesis-style config gives at the top level, is named as such (the job's own list would
      // not hold it).
      std::vector<std::string> job_keys, plugin_keys;
      for (const auto& spec : known) job_keys.push_back(spec.key);
      for (const auto* schema : {&algorithm_schema, &skill_schema})
        for (const auto& spec : *schema) plugin_keys.push_back(spec.key);
      const bool near_a_job_key = !nearestName(key, job_keys).empty();  // then the job's own error says so
      // A thesis-style optimizer key with no algorithm to give it to.
      if (inSchema(known, "algorithm") && !config.find("algorithm") && !near_a_job_key)
        throw InputError(config.at(key).where.describe() + ": unknown setting '" + key +
                         "', and the config names no algorithm: an optimizer's setting given at the top level needs "
                         "algorithm = \"<name>\"; (skillforge plugins lists the optimizers)");
      const std::string near = nearestName(key, plugin_keys);
      if (!near.empty() && !near_a_job_key)
        throw InputError(config.at(key).where.describe() + ": unknown setting '" + key + "'; did you mean '" + near +
                         "' (a setting of the " + (inSchema(algorithm_schema, near) ? "algorithm" : "skill model") +
                         ", which may be given at the top level)?");
    }
  }
  return config;
}

Settings readJobConfig(const std::filesystem::path& file, PluginRegistry& registry, const SettingsSchema& known) {
  const Settings given = readConfigFile(file);
  if (const Value* plugins = given.find("plugins"); plugins && plugins->is(Value::Type::List))
    for (const Value& plugin : plugins->items()) registry.addFile(plugin);
  return readThesisKeys(given, registry, known);
}

}  // namespace skillforge::kernel
