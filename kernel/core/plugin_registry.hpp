// Where plugins are found and which one a config's name means.
//
// Search order: files named in the config ('plugins'), then each folder of
// SKILLFORGE_PLUGIN_PATH (colon-separated), then the kernel's own plugin folder next to the
// executable. A plugin of kind K and name N is the file skillforge_K_N.so, so a lookup loads
// only the plugin it needs; `skillforge plugins` loads every file to list it.
#pragma once

#include <deque>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/plugin_library.hpp"
#include "skillforge/settings.hpp"

namespace skillforge::kernel {

class PluginRegistry {
 public:
  // SKILLFORGE_PLUGIN_PATH's folders, then the folder installed next to the executable.
  static std::vector<std::filesystem::path> defaultSearchPath();

  explicit PluginRegistry(std::vector<std::filesystem::path> search_path);

  // A plugin file named in a config, loaded now; preferred over the search path's plugins.
  // `named_at` is the config value that names it, for messages.
  void addFile(const Value& named_at);

  // The plugin that `name` (a config value, for messages) names. Throws InputError for an
  // unknown name, listing the plugins of that kind that exist, and for a file that fails.
  const PluginLibrary& get(PluginKind kind, const Value& name);

  struct Failure {
    std::filesystem::path file;
    std::string reason;
  };
  struct Listing {
    std::vector<PluginLibrary> plugins;
    std::vector<Failure> failures;
  };
  // Every plugin file found, loaded; the ones that fail are listed with why.
  Listing listAll() const;

  // The names of the plugins of a kind that exist, without loading them.
  std::vector<std::string> namesOf(PluginKind kind) const;

  const std::vector<std::filesystem::path>& searchPath() const { return search_path_; }
  // The plugins loaded so far (by get() and addFile()), in no particular order.
  const std::deque<PluginLibrary>& loaded() const { return loaded_; }

 private:
  std::vector<std::filesystem::path> candidateFiles() const;

  std::vector<std::filesystem::path> search_path_;
  std::deque<PluginLibrary> loaded_;  // a deque: get() hands out references that must stay valid
};

}  // namespace skillforge::kernel
