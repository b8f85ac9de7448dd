// skillforge plugins [--json]: every plugin found, and the files that failed to load and why.
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "core/plugin_registry.hpp"

namespace skillforge::cli {
namespace {

nlohmann::ordered_json defaultJson(const Value& v) {
  switch (v.type()) {
    case Value::Type::Bool: return v.asBool();
    case Value::Type::Int: return v.asInt();
    case Value::Type::Float: return v.asFloat();
    case Value::Type::String: return v.asString();
    default: return nullptr;
  }
}

void run(bool as_json) {
  const kernel::PluginRegistry registry(kernel::PluginRegistry::defaultSearchPath());
  const auto listing = registry.listAll();

  if (as_json) {
    nlohmann::ordered_json out = {{"plugins", nlohmann::ordered_json::array()}, {"failures", nlohmann::ordered_json::array()},
                          {"search_path", nlohmann::ordered_json::array()}};
    for (const auto& dir : registry.searchPath()) out["search_path"].push_back(dir.string());
    for (const auto& p : listing.plugins) {
      const PluginInfo& info = p.info();
      nlohmann::ordered_json settings = nlohmann::ordered_json::array();
      for (const auto& s : *info.schema)
        settings.push_back({{"key", s.key},
                            {"type", Value::typeName(s.default_value.type())},
                            {"default", s.required ? nullptr : defaultJson(s.default_value)},
                            {"required", s.required},
                            {"description", s.description}});
      out["plugins"].push_back({{"kind", toString(info.kind)}, {"name", info.name},
                                {"version", info.version}, {"description", info.description},
                                {"sdk_version", info.sdk_version}, {"file", p.file().string()},
                                {"settings", settings}});
    }
    for (const auto& f : listing.failures)
      out["failures"].push_back({{"file", f.file.string()}, {"reason", f.reason}});
    std::cout << out.dump(2) << '\n';
    return;
  }

  std::map<std::string, std::vector<const kernel::PluginLibrary*>> by_kind;
  for (const auto& p : listing.plugins) by_kind[toString(p.info().kind)].push_back(&p);
  for (const auto& [kind, plugins] : by_kind) {
    std::cout << kind << ":\n";
    for (const auto* p : plugins)
      std::cout << "  " << p->info().name << " " << p->info().version << "  " << p->info().description
                << "\n      " << p->file().string() << '\n';
  }
  if (listing.plugins.empty()) std::cout << "no plugins found\n";
  for (const auto& f : listing.failures) std::cout << "not loaded: " << f.reason << '\n';
  std::cout << "searched:";
  for (const auto& dir : registry.searchPath()) std::cout << ' ' << dir.string();
  std::cout << '\n';
}

}  // namespace

void addPluginsCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("plugins", "List every plugin found: kind, name, version, description, file");
  auto* as_json = cmd->add_flag("--json", "print JSON (with each plugin's settings)");
  cmd->callback([as_json, &exit_code] {
    run(as_json->count() > 0);
    exit_code = 0;
  });
}

}  // namespace skillforge::cli
