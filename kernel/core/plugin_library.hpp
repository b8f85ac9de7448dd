// One plugin file, checked and loaded. Everything that can be wrong with a plugin file is found
// here, in an order that runs no plugin code until the file is known to be a plugin built for
// this kernel's ABI and C++ library.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "skillforge/plugin.hpp"

namespace skillforge::kernel {

class PluginLibrary {
 public:
  // Throws InputError with one line naming the file and what to do: missing file, not a
  // shared object, no SkillForge entry points, another SDK ABI, unresolved symbols, another
  // compiler/standard library.
  static PluginLibrary open(const std::filesystem::path& file);

  const std::filesystem::path& file() const { return file_; }
  const PluginInfo& info() const { return *info_; }
  // "optimizer 'random'"
  std::string label() const;
  // "optimizer 'random' (/path/skillforge_optimizer_random.so)"
  std::string describe() const;
  // The address of an exported symbol, or nullptr.
  void* symbol(const char* name) const;
  // Held by every object the plugin made: the library stays loaded while any of them lives.
  std::shared_ptr<const void> keepAlive() const { return library_; }

 private:
  std::filesystem::path file_;
  std::shared_ptr<const void> library_;
  const PluginInfo* info_ = nullptr;
};

// The file name a plugin of this kind and name is built under (skillforge_add_plugin).
std::string pluginFileName(PluginKind kind, const std::string& name);

}  // namespace skillforge::kernel
