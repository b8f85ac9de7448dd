// Loads a real skill-model plugin through the kernel's loader, on a behaviour written by the
// test, with selection settings written as libconfig text.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>

#include "core/config_file.hpp"
#include "core/plugin_objects.hpp"
#include "core/plugin_registry.hpp"
#include "run_command.hpp"
#include "skillforge/skill.hpp"

namespace skillforge::test {

class SkillModelTest : public ::testing::Test {
 protected:
  std::filesystem::path dir = testDir();
  kernel::PluginRegistry registry{{kPluginDir}};
  Settings settings;

  std::unique_ptr<SkillModel> load(const std::string& model, const std::string& xml, const std::string& selection = "",
                                   const std::string& file_name = "b.xml") {
    const auto file = dir / file_name;
    std::ofstream(file) << xml;
    return loadFile(model, file.string(), selection);
  }

  std::unique_ptr<SkillModel> loadFile(const std::string& model, const std::string& file, const std::string& selection = "") {
    const auto& plugin = registry.get(PluginKind::SkillModel, Value(model));
    settings = kernel::applySchema(kernel::readConfigFile(writeConfig(dir, "selection.cfg", selection)),
                                   *plugin.info().schema, plugin.label());
    return kernel::makeSkillModel(plugin, SkillModelContext{settings, file});
  }

  std::string errorOf(const std::string& model, const std::string& xml, const std::string& selection = "") {
    try {
      load(model, xml, selection);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }

  static Perception at(double time_s, const JointAngles& angles = {}) {
    Perception p;
    p.time_s = time_s;
    p.joint_angle_deg = angles;
    return p;
  }
};

inline std::size_t J(const char* name) { return *jointIndex(name); }

}  // namespace skillforge::test
