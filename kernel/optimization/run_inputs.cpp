#include "optimization/run_inputs.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/config_file.hpp"
#include "core/settings_json.hpp"

namespace skillforge::kernel {
namespace fs = std::filesystem;
namespace {

// FNV-1a, 64 bits: tells contents apart; not a defence against anyone.
std::string contentHash(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::uint64_t h = 1469598103934665603ULL;
  for (char c; in.get(c);) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  std::ostringstream out;
  out << std::hex << h;
  return out.str();
}

// A string setting that names an existing file (relative to its config) stands for that file's
// content too.
void addFileContent(RunInputs& out, const std::string& what, const Value& v) {
  std::error_code error;
  const fs::path file = resolveConfigPath(v);
  if (!v.asString().empty() && fs::is_regular_file(file, error)) out[what + " (content)"] = contentHash(file);
}

void flatten(RunInputs& out, const std::string& path, const Value& v) {
  switch (v.type()) {
    case Value::Type::Group:
      for (const auto& [key, member] : v.members()) flatten(out, path.empty() ? key : path + "." + key, member);
      break;
    case Value::Type::List:
      out[path] = settingsJson(v).dump();
      for (std::size_t i = 0; i < v.items().size(); ++i)
        if (v.items()[i].is(Value::Type::String) || v.items()[i].is(Value::Type::List))
          flatten(out, path + "[" + std::to_string(i) + "]", v.items()[i]);
      break;
    case Value::Type::String:
      out[path] = settingsJson(v).dump();
      addFileContent(out, path, v);
      break;
    default:
      out[path] = settingsJson(v).dump();
  }
}

}  // namespace

RunInputs runInputs(const Settings& config, const ExperimentOverrides& overrides, std::uint64_t seed,
                    const PluginRegistry& registry) {
  RunInputs out;
  flatten(out, "", config);
  out.erase("seed");  // the seed below is the one in force (--seed may override it)
  out["seed in force"] = std::to_string(seed);
  if (overrides.simulator) flatten(out, "--simulator", *overrides.simulator);
  if (overrides.behaviour) {
    out["--behaviour"] = overrides.behaviour->string();
    out["--behaviour (content)"] = contentHash(*overrides.behaviour);
  }
  if (overrides.experiments) out["--experiments"] = std::to_string(*overrides.experiments);
  for (const PluginLibrary& plugin : registry.loaded())
    out["plugin " + plugin.label()] = std::string(plugin.info().version) + " (SDK " + plugin.info().sdk_version + ")";
  return out;
}

void writeRunInputs(const fs::path& run_dir, const RunInputs& inputs) {
  const fs::path file = run_dir / "inputs.json";
  std::ofstream out(file);
  if (!(out << nlohmann::ordered_json(inputs).dump(1) << '\n'))
    throw InputError(file.string() + ": cannot write the run's inputs");
}

bool checkRunInputs(const fs::path& run_dir, const RunInputs& now, const std::string& free_prefix) {
  const fs::path file = run_dir / "inputs.json";
  std::ifstream in(file);
  if (!in) return false;
  RunInputs then;
  try {
    then = nlohmann::json::parse(in).get<RunInputs>();
  } catch (const std::exception&) {
    throw InputError(file.string() + ": not the inputs a run recorded (unreadable JSON); start a new run");
  }
  std::vector<std::string> changes;
  const auto shown = [](const RunInputs& m, const std::string& key) {
    const auto it = m.find(key);
    return it == m.end() ? std::string("(none)") : it->second;
  };
  RunInputs keys = then;
  keys.insert(now.begin(), now.end());
  for (const auto& [key, unused] : keys) {
    const std::string a = shown(then, key), b = shown(now, key);
    if (a == b || (!free_prefix.empty() && key.rfind(free_prefix, 0) == 0)) continue;
    if (key.size() > 10 && key.compare(key.size() - 10, 10, " (content)") == 0)
      changes.push_back(key.substr(0, key.size() - 10) + ": the file's content changed");
    else
      changes.push_back(key + ": " + a + " -> " + b);
  }
  if (changes.empty()) return true;
  std::string list;
  for (std::size_t i = 0; i < changes.size() && i < 4; ++i) list += (i ? "; " : "") + changes[i];
  if (changes.size() > 4) list += "; and " + std::to_string(changes.size() - 4) + " more";
  const bool budget = std::any_of(changes.begin(), changes.end(), [](const std::string& c) { return c.rfind("budget.", 0) == 0; });
  throw InputError(file.string() + ": the run was started with other inputs (" + list +
                   "); resume it with the config, files, plugins and seed it was started with" +
                   (budget ? " (for a longer run, --budget N)" : "") + ", or start a new run");
}

}  // namespace skillforge::kernel
