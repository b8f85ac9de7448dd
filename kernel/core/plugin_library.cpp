#include "core/plugin_library.hpp"

#include <boost/dll/shared_library.hpp>

#include <algorithm>
#include <cstring>
#include <system_error>

#include "core/elf_symbols.hpp"

namespace skillforge::kernel {
namespace {

namespace dll = boost::dll;

const std::string kAbiSymbol = "skillforge_abi_" + std::to_string(SKILLFORGE_ABI_VERSION);
const char* const kHowToBuild =
    "build it with skillforge_add_plugin() and a SKILLFORGE_*_PLUGIN macro (docs/sdk.md)";

bool has(const std::vector<std::string>& symbols, const std::string& name) {
  return std::find(symbols.begin(), symbols.end(), name) != symbols.end();
}

// "libfoo.so: undefined symbol: bar" out of Boost.DLL's longer text.
std::string loaderMessage(const std::exception& e) {
  std::string text = e.what();
  const std::string marker = "dlerror system message: ";
  if (const auto at = text.find(marker); at != std::string::npos) {
    text = text.substr(at + marker.size());
    if (!text.empty() && text.back() == ']') text.pop_back();
  }
  return text;
}

bool validKind(PluginKind kind) {
  const int k = static_cast<int>(kind);
  return k >= static_cast<int>(PluginKind::Simulator) && k <= static_cast<int>(PluginKind::Objective);
}

}  // namespace

PluginLibrary PluginLibrary::open(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw InputError(name + ": plugin file not found; check the path (config 'plugins', "
                            "SKILLFORGE_PLUGIN_PATH) or build the plugin");
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(name + ": not a regular file; a plugin is a shared object (.so)");

  const ElfExports exports = readElfExports(file);
  if (!exports.is_elf || !exports.is_shared_object)
    throw InputError(name + ": not a shared object" +
                     (exports.is_elf ? " (an ELF executable or object file)" : "") + "; " +
                     kHowToBuild);
  if (!has(exports.symbols, kAbiSymbol)) {
    for (const auto& symbol : exports.symbols)
      if (symbol.rfind("skillforge_abi_", 0) == 0)
        throw InputError(name + ": built against SkillForge SDK ABI " +
                         symbol.substr(std::strlen("skillforge_abi_")) + ", but this kernel has ABI " +
                         std::to_string(SKILLFORGE_ABI_VERSION) + " (SDK " +
                         SKILLFORGE_SDK_VERSION_STRING + "); rebuild the plugin against this SDK");
    throw InputError(name + ": not a SkillForge plugin (it exports no " + kAbiSymbol + "); " +
                     kHowToBuild);
  }
  for (const char* required : {"skillforge_plugin_info", "skillforge_plugin_compiler_tag"})
    if (!has(exports.symbols, required))
      throw InputError(name + ": incomplete SkillForge plugin (no " + required + "); " + kHowToBuild);

  PluginLibrary plugin;
  plugin.file_ = file;
  std::shared_ptr<dll::shared_library> library;
  try {
    // rtld_now: an unresolved symbol fails here, not as an abort at its first call.
    library = std::make_shared<dll::shared_library>(
        file, dll::load_mode::rtld_now | dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw InputError(name + ": cannot be loaded: " + loaderMessage(e) +
                     "; rebuild it linking everything it uses (skillforge_add_plugin links with "
                     "--no-undefined to catch this at build time)");
  }
  plugin.library_ = library;

  using TagFn = const char* (*)();
  const std::string tag = reinterpret_cast<TagFn>(plugin.symbol("skillforge_plugin_compiler_tag"))();
  if (tag != SKILLFORGE_COMPILER_TAG)
    throw InputError(name + ": built for " + tag + ", but this kernel is " +
                     SKILLFORGE_COMPILER_TAG +
                     "; rebuild the plugin with the same compiler and C++ standard library");

  using InfoFn = const PluginInfo* (*)();
  plugin.info_ = reinterpret_cast<InfoFn>(plugin.symbol("skillforge_plugin_info"))();
  if (!plugin.info_ || !validKind(plugin.info_->kind) || !plugin.info_->name ||
      !*plugin.info_->name || !plugin.info_->schema)
    throw InputError(name + ": its plugin info is incomplete (kind, name, schema); " + kHowToBuild);
  return plugin;
}

std::string PluginLibrary::label() const {
  return std::string(toString(info_->kind)) + " '" + info_->name + "'";
}

std::string PluginLibrary::describe() const { return label() + " (" + file_.string() + ")"; }

void* PluginLibrary::symbol(const char* name) const {
  const auto& library = *static_cast<const dll::shared_library*>(library_.get());
  if (!library.has(name)) return nullptr;
  return reinterpret_cast<void*>(&library.get<void()>(name));
}

std::string pluginFileName(PluginKind kind, const std::string& name) {
  return std::string("skillforge_") + toString(kind) + "_" + name + ".so";
}

}  // namespace skillforge::kernel
