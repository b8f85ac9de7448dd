// A behaviour file made into its skill model, with the plugin its type names (SlotBehavior ->
// slot) and no selection: what an experiment's `prepare`, a plan's actions and a calibration run.
#pragma once

#include <filesystem>
#include <memory>

#include "core/plugin_registry.hpp"
#include "core/plugin_selection.hpp"
#include "skillforge/skill.hpp"

namespace skillforge::kernel {

struct LoadedBehaviour {
  SelectedPlugin plugin;               // keeps the plugin loaded and its settings alive
  std::unique_ptr<SkillModel> model;
  std::filesystem::path file;

  // A skill with the behaviour's own (hand-made or optimized) values.
  std::unique_ptr<Skill> build() const { return model->build(initialPoint(model->parameters())); }
};

// The skill plugin for a `behaviour = { file; model; ... }` group: `model`, or the one the
// file's type names; the group's other settings (less file and model) are the plugin's.
SelectedPlugin selectSkillModel(PluginRegistry& registry, const Value& group, const std::filesystem::path& file);

// Throws InputError naming the file (and `where`, the config line that named it).
LoadedBehaviour loadBehaviour(PluginRegistry& registry, const std::filesystem::path& file, const Value& where);

}  // namespace skillforge::kernel
