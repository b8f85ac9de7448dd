// A search plugin with its default settings, as a plan config naming it would get it (the
// planning tests share it).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/plugin_objects.hpp"
#include "core/plugin_selection.hpp"

namespace skillforge::test {

inline std::unique_ptr<SearchMethod> searchPlugin(kernel::PluginRegistry& registry, const std::string& name) {
  Value group = Value::group();
  group.set("name", Value(name));
  static std::vector<std::unique_ptr<kernel::SelectedPlugin>> kept;  // the settings outlive the method
  kept.push_back(
      std::make_unique<kernel::SelectedPlugin>(kernel::selectPlugin(registry, PluginKind::SearchMethod, group)));
  return kernel::makeSearchMethod(*kept.back()->plugin, SearchMethodContext{kept.back()->settings});
}

}  // namespace skillforge::test
