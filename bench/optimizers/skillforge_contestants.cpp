// SkillForge's optimizer plugins in the benchmark, each at its defaults, as a user gets them:
// the problem's scale (problem.scale, a tenth of the box's width by default) sets their steps and
// spreads. Nothing is tuned per cell or per algorithm; --set changes any setting.
#include <algorithm>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "contestants.hpp"
#include "core/plugin_objects.hpp"
#include "core/plugin_registry.hpp"
#include "core/plugin_selection.hpp"

namespace skillforge::bench {
namespace {

struct PluginSetup {
  std::string algorithm;
  std::vector<std::pair<std::string, Value>> settings;
};

std::string describe(const PluginSetup& setup) {
  std::string text;
  for (const auto& [key, value] : setup.settings) {
    if (!text.empty()) text += ", ";
    text += key + " = " +
            (value.is(Value::Type::Bool)    ? std::string(value.asBool() ? "true" : "false")
             : value.is(Value::Type::String) ? "\"" + value.asString() + "\""
             : value.is(Value::Type::Int)    ? std::to_string(value.asInt())
                                          : fmt::format("{:g}", value.asFloat()));
  }
  return text.empty() ? "defaults" : text;
}

SearchSpace spaceFrom(const kernel::BenchmarkProblem& problem, const ParameterVector& start) {
  SearchSpace space = problem.space();
  for (std::size_t i = 0; i < space.size(); ++i) space[i].initial = start[i];
  return space;
}

void runPlugin(const kernel::SelectedPlugin& plugin, const RunInput& in) {
  ParameterVector start = initialPoint(in.problem.space());  // the box's centre, as every contestant
  Random restarts(in.seed ^ 0x5f0e5f0eULL);
  for (std::uint64_t attempt = 0; !in.objective.spent(); ++attempt) {
    const SearchSpace space = spaceFrom(in.problem, start);
    auto optimizer = kernel::makeOptimizer(
        *plugin.plugin, OptimizerContext{plugin.settings, space, splitMix64(in.seed + kSplitMix64Increment * attempt)});
    try {
      while (!optimizer->done()) {
        const auto batch = optimizer->ask();
        std::vector<double> fitness;
        for (const auto& x : batch) fitness.push_back(-in.objective(x));
        optimizer->tell(batch, fitness);
      }
    } catch (const BudgetSpent&) {
      return;
    }
    for (std::size_t i = 0; i < start.size(); ++i) start[i] = restarts.uniform(space[i].lower, space[i].upper);
  }
}

}  // namespace

std::vector<Contestant> skillforgeContestants(const std::string& plugin_dir, const std::vector<std::string>& overrides) {
  std::vector<PluginSetup> setups = {{"random", {}}, {"hc", {}},   {"hcr", {}},  {"sa", {}},
                                     {"ga", {}},     {"tabu", {}}, {"cmaes", {}}, {"de", {}}};
#ifdef SKILLFORGE_BENCH_WITH_NLOPT_PLUGIN
  setups.push_back({"nlopt", {}});  // BOBYQA through the bridge: steps from the scale, restarts from the best
#endif
  for (const std::string& o : overrides) {  // "sf:ALGORITHM.KEY=VALUE"
    const auto dot = o.find('.'), eq = o.find('=');
    if (o.rfind("sf:", 0) != 0 || dot == std::string::npos || eq == std::string::npos || eq < dot)
      throw std::runtime_error("--set '" + o + "': expected sf:ALGORITHM.KEY=VALUE (a number, true, false or a word), e.g. sf:cmaes.sigma0=2");
    const std::string algorithm = o.substr(3, dot - 3), key = o.substr(dot + 1, eq - dot - 1);
    const std::string text = o.substr(eq + 1);
    auto setup = std::find_if(setups.begin(), setups.end(), [&](const PluginSetup& s) { return s.algorithm == algorithm; });
    if (setup == setups.end()) throw std::runtime_error("--set '" + o + "': no SkillForge algorithm '" + algorithm + "'");
    const bool number = !text.empty() && text.find_first_not_of("+-0123456789.eE") == std::string::npos;
    const Value value = text == "true" || text == "false" ? Value(text == "true")
                        : !number                         ? Value(text)  // a string: sf:cmaes.restartRegime=bipop
                        : text.find_first_of(".eE") == std::string::npos ? Value(static_cast<std::int64_t>(std::stoll(text)))
                                                                          : Value(std::stod(text));
    auto it = std::find_if(setup->settings.begin(), setup->settings.end(), [&](const auto& kv) { return kv.first == key; });
    if (it != setup->settings.end()) it->second = value;
    else setup->settings.emplace_back(key, value);
  }
  auto registry = std::make_shared<kernel::PluginRegistry>(std::vector<std::filesystem::path>{plugin_dir});
  std::vector<Contestant> out;
  for (const auto& setup : setups) {
    Value group = Value::group();
    group.set("name", Value(setup.algorithm));
    for (const auto& [key, value] : setup.settings) group.set(key, value);
    // Loaded and checked once, here; each run makes its own optimizer from it.
    auto selected = std::make_shared<kernel::SelectedPlugin>(kernel::selectPlugin(*registry, PluginKind::Optimizer, group));
    out.push_back({"sf:" + setup.algorithm, "SkillForge", describe(setup),
                   [registry, selected](const RunInput& in) { runPlugin(*selected, in); }});
  }
  return out;
}

}  // namespace skillforge::bench
