// Planner speed: planning time and expansions per second for the thesis's five experiments
// (table 4.3) with each search plugin. The thesis planned inside its 20 ms agent cycle.
//   ./build/bin/skillforge_bench_planner
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <string>

#include "planning/plan_job.hpp"

namespace {

namespace fs = std::filesystem;
using namespace skillforge::kernel;

// `search` is a plugin name, "astar_w3": weighted A*, weight 3, or "astar_lattice": A* whose
// heuristic adds the lattice table's bound (PlanningSpec::lattice_table; the tables are made
// in the first iteration, which google-benchmark's warm-up run absorbs).
const PlanJob& job(int experiment, const std::string& search) {
  static PluginRegistry registry({fs::path(SKILLFORGE_PLUGIN_DIR)});
  static std::map<std::string, std::unique_ptr<PlanJob>> jobs;
  const std::string key = std::to_string(experiment) + search;
  auto& slot = jobs[key];
  if (!slot) {
    std::ifstream in(std::string(SKILLFORGE_SOURCE_DIR) + "/configs/plan_exp" + std::to_string(experiment) + ".cfg");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string plugin = search == "astar_w3"        ? "\"astar\"; weight = 3.0"
                               : search == "astar_lattice" ? "\"astar\""
                                                           : "\"" + search + "\"";
    text.replace(text.find("\"astar\""), 7, plugin);
    text.replace(text.find("../domains/"), 11, std::string(SKILLFORGE_SOURCE_DIR) + "/domains/");
    const fs::path file = fs::temp_directory_path() / ("skillforge_bench_plan" + key + ".cfg");
    std::ofstream(file) << text;
    slot = std::make_unique<PlanJob>(file, registry);
  }
  return *slot;
}

void plan(benchmark::State& state, const std::string& search) {
  const PlanJob& j = job(static_cast<int>(state.range(0)), search);
  PlanningSpec spec = j.spec();
  spec.lattice_table = search == "astar_lattice";
  if (spec.lattice_table) j.plan(spec);  // the tables, made once
  double expanded = 0;
  bool reached = true;
  for (auto _ : state) {
    const PlanOutcome o = j.plan(spec);
    expanded += static_cast<double>(o.expanded);
    reached = reached && o.reached_goal;
  }
  state.counters["expanded"] = benchmark::Counter(expanded / double(state.iterations()));
  state.counters["expansions_per_s"] = benchmark::Counter(expanded, benchmark::Counter::kIsRate);
  if (!reached) state.SkipWithError("the goal was not reached");
}

}  // namespace

BENCHMARK_CAPTURE(plan, astar, std::string("astar"))->DenseRange(1, 5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(plan, astar_lattice, std::string("astar_lattice"))->DenseRange(1, 5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(plan, astar_weight3, std::string("astar_w3"))->DenseRange(1, 5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(plan, arastar, std::string("arastar"))->DenseRange(1, 5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(plan, greedy, std::string("greedy"))->DenseRange(1, 5)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
