#include "core/plugin_registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <set>
#include <system_error>

#include "core/config_file.hpp"
#include "core/nearest_name.hpp"

#ifndef SKILLFORGE_PLUGIN_RELDIR
#error "SKILLFORGE_PLUGIN_RELDIR (the plugin folder relative to the executable) must be defined"
#endif

namespace skillforge::kernel {
namespace fs = std::filesystem;
namespace {

constexpr PluginKind kKinds[] = {PluginKind::Simulator, PluginKind::SkillModel,
                                 PluginKind::Optimizer, PluginKind::SearchMethod,
                                 PluginKind::Executor, PluginKind::Objective};

// skillforge_<kind>_<name>.so -> (kind, name)
std::optional<std::pair<PluginKind, std::string>> parseFileName(const fs::path& file) {
  const std::string stem = file.filename().string();
  const std::string prefix = "skillforge_", suffix = ".so";
  if (stem.size() <= prefix.size() + suffix.size() || stem.rfind(prefix, 0) != 0 ||
      stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) != 0)
    return std::nullopt;
  const std::string rest = stem.substr(prefix.size(), stem.size() - prefix.size() - suffix.size());
  for (PluginKind kind : kKinds) {
    const std::string k = std::string(toString(kind)) + "_";
    if (rest.size() > k.size() && rest.rfind(k, 0) == 0) return std::make_pair(kind, rest.substr(k.size()));
  }
  return std::nullopt;
}

std::string joinPaths(const std::vector<fs::path>& paths) {
  std::vector<std::string> names;
  for (const auto& p : paths) names.push_back(p.string());
  return joinNames(names);
}

}  // namespace

std::vector<fs::path> PluginRegistry::defaultSearchPath() {
  std::vector<fs::path> path;
  if (const char* env = std::getenv("SKILLFORGE_PLUGIN_PATH")) {
    std::string list = env;
    std::size_t start = 0;
    while (start <= list.size()) {
      const std::size_t end = std::min(list.find(':', start), list.size());
      if (end > start) path.emplace_back(list.substr(start, end - start));
      start = end + 1;
    }
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) path.push_back((exe.parent_path() / SKILLFORGE_PLUGIN_RELDIR).lexically_normal());
  return path;
}

PluginRegistry::PluginRegistry(std::vector<fs::path> search_path)
    : search_path_(std::move(search_path)) {}

void PluginRegistry::addFile(const Value& named_at) {
  const fs::path file = resolveConfigPath(named_at);
  try {
    loaded_.push_front(PluginLibrary::open(file));
  } catch (const InputError& e) {
    throw InputError(named_at.where.describe() + ": " + e.what());
  }
}

std::vector<fs::path> PluginRegistry::candidateFiles() const {
  std::vector<fs::path> files;
  for (const auto& dir : search_path_) {
    std::error_code ec;
    std::vector<fs::path> here;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      if (parseFileName(it->path())) here.push_back(it->path());
    std::sort(here.begin(), here.end());
    files.insert(files.end(), here.begin(), here.end());
  }
  return files;
}

std::vector<std::string> PluginRegistry::namesOf(PluginKind kind) const {
  std::set<std::string> names;
  for (const auto& plugin : loaded_)
    if (plugin.info().kind == kind) names.insert(plugin.info().name);
  for (const auto& file : candidateFiles())
    if (auto parsed = parseFileName(file); parsed && parsed->first == kind) names.insert(parsed->second);
  return {names.begin(), names.end()};
}

const PluginLibrary& PluginRegistry::get(PluginKind kind, const Value& name_value) {
  const std::string& name = name_value.asString();
  for (const auto& plugin : loaded_)
    if (plugin.info().kind == kind && name == plugin.info().name) return plugin;

  const std::string file_name = pluginFileName(kind, name);
  for (const auto& dir : search_path_) {
    const fs::path file = dir / file_name;
    std::error_code ec;
    if (!fs::exists(file, ec)) continue;
    try {
      PluginLibrary plugin = PluginLibrary::open(file);
      if (plugin.info().kind != kind || name != plugin.info().name)
        throw InputError(file.string() + ": its file name says " + toString(kind) + " '" + name +
                         "' but the plugin says it is " + plugin.describe() +
                         "; rename the file or fix the plugin's macro");
      loaded_.push_back(std::move(plugin));
      return loaded_.back();
    } catch (const InputError& e) {
      throw InputError(name_value.where.describe() + ": " + e.what());
    }
  }

  const std::vector<std::string> known = namesOf(kind);
  const std::string near = nearestName(name, known);
  throw InputError(name_value.where.describe() + ": unknown " + toString(kind) + " '" + name + "'" +
                   (near.empty() ? "" : "; did you mean '" + near + "'?") + " (available: " +
                   joinNames(known) + "; searched: " + joinPaths(search_path_) + ")");
}

PluginRegistry::Listing PluginRegistry::listAll() const {
  Listing listing;
  listing.plugins.assign(loaded_.begin(), loaded_.end());
  for (const auto& file : candidateFiles()) {
    try {
      listing.plugins.push_back(PluginLibrary::open(file));
    } catch (const InputError& e) {
      listing.failures.push_back({file, e.what()});
    }
  }
  return listing;
}

}  // namespace skillforge::kernel
