// Planner on many problems: a seeded generator (tests/support/planning_problems.hpp) makes
// random starts, goals and obstacle sets on the field in domains I and II; each search plugin
// solves each at its defaults (limits.maxExpansions = 100000, or --max-expansions; no wall-clock
// limit), and A*'s cost is checked against a uniform-cost search on small problems of the same
// generator.
//   ./build/bin/skillforge_bench_planner_problems [--problems 40] [--seed 1] [--clearance 0.3]
//       [--max-distance 0 (anywhere on the field)] [--checks 6] [--lattice] [--max-expansions N]
// --lattice adds the lattice table's bound to the heuristic (PlanningSpec::lattice_table); the
// set-up column is then mostly the tables' making (once per domain, tolerance and heading
// offset in the process, so the first problems pay it).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "planning/obstacle_enclosure.hpp"
#include "planning_problems.hpp"
#include "search_plugin.hpp"

namespace {

using namespace skillforge;
using namespace skillforge::kernel;

struct Row {
  double ms, setup_ms;
  std::size_t expansions;
  bool reached;
  SearchStop stop;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("SkillForge planner on generated problems");
  unsigned problems = 40, seed = 1;
  unsigned checks = 6;
  double clearance = 0.3, max_distance = 0;
  bool lattice = false;
  SearchLimits limits;  // the plan configs' defaults: 100000 expansions, no time limit
  app.add_option("--problems", problems);
  app.add_option("--seed", seed);
  app.add_option("--clearance", clearance);
  app.add_option("--max-distance", max_distance, "goals at most this far from the start, m (0: anywhere on the field)");
  app.add_option("--checks", checks, "small problems on which A* is checked against uniform-cost search");
  app.add_flag("--lattice", lattice, "the heuristic adds the lattice table's bound");
  app.add_option("--max-expansions", limits.max_expansions, "each search's limit (limits.maxExpansions)");
  CLI11_PARSE(app, argc, argv);

  PluginRegistry registry({std::filesystem::path(SKILLFORGE_PLUGIN_DIR)});
  const std::vector<std::string> searches = {"astar", "arastar", "greedy"};
  std::vector<std::unique_ptr<SearchMethod>> methods;
  for (const std::string& name : searches) methods.push_back(test::searchPlugin(registry, name));
  std::map<std::string, PlanningDomain> domains;
  for (const char* d : {"domain_I.cfg", "domain_II.cfg"})
    domains.emplace(d, PlanningDomain::read(std::string(SKILLFORGE_SOURCE_DIR) + "/domains/" + d));

  std::map<std::string, std::vector<Row>> rows;
  int checked = 0, equal = 0;
  double worst_ratio = 1;  // greedy's cost / A*'s
  std::vector<double> greedy_ratios;
  std::printf("| # | domain | distance m | obstacles | A* ms | A* expansions | reached | ARA* ms | greedy ms | greedy/A* cost |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  int enclosed = 0;  // goals that `plan` reports unreachable without a search (obstacle_enclosure.hpp)
  for (unsigned i = 0; i < problems; ++i) {
    planning_problems::Generated g = planning_problems::generate(seed, i, clearance, max_distance);
    g.spec.lattice_table = lattice;
    const PlanningDomain& domain = domains.at(g.domain);
    enclosed += findEnclosure({g.spec.start.x_m, g.spec.start.y_m}, {g.spec.goal.x_m, g.spec.goal.y_m},
                              g.spec.position_tolerance_m, g.spec.obstacles, g.spec.obstacle_clearance_m)
                    .enclosed;
    std::map<std::string, SearchResult> results;
    for (std::size_t k = 0; k < searches.size(); ++k) {
      const auto made = std::chrono::steady_clock::now();
      PlanningProblem problem(domain, g.spec);
      const double setup_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - made).count();
      const auto t0 = std::chrono::steady_clock::now();
      results[searches[k]] = methods[k]->solve(problem, limits);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      rows[searches[k]].push_back({ms, setup_ms, results[searches[k]].expansions, results[searches[k]].reached_goal, results[searches[k]].stop});
    }
    const SearchResult& a = results["astar"];
    const double ratio = a.reached_goal && results["greedy"].reached_goal ? results["greedy"].cost / a.cost : 0;
    if (ratio > 0) greedy_ratios.push_back(ratio), worst_ratio = std::max(worst_ratio, ratio);
    std::printf("| %u | %s | %.2f | %zu | %.3f | %zu | %s | %.3f | %.3f | %.2f |\n", i, g.domain.c_str(), g.distance_m,
                g.spec.obstacles.size(), rows["astar"].back().ms, a.expansions, a.reached_goal ? "yes" : "no",
                rows["arastar"].back().ms, rows["greedy"].back().ms, ratio);
  }
  std::printf("\n| search | reached | cut off by the limit | unreachable | median ms | worst ms | median expansions | worst expansions | "
              "median set-up ms | worst set-up ms |\n"
              "|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& name : searches) {
    std::vector<double> ms, expansions, setup;
    int reached = 0, cut = 0, unreachable = 0;
    for (const Row& r : rows[name]) {
      ms.push_back(r.ms), expansions.push_back(double(r.expansions)), setup.push_back(r.setup_ms), reached += r.reached;
      cut += r.stop == SearchStop::Expansions;
      unreachable += r.stop == SearchStop::Exhausted;
    }
    std::printf("| %s | %d of %zu | %d | %d | %.3f | %.3f | %.0f | %.0f | %.3f | %.3f |\n", name.c_str(), reached, rows[name].size(),
                cut, unreachable, median(ms), *std::max_element(ms.begin(), ms.end()), median(expansions),
                *std::max_element(expansions.begin(), expansions.end()), median(setup), *std::max_element(setup.begin(), setup.end()));
  }
  std::printf("\nGoals enclosed by the obstacles' clearances (plan reports them unreachable without a search): %d of %u\n",
              enclosed, problems);
  // Exactness, on problems small enough for a search without a heuristic (as the tests do).
  for (unsigned i = 0; checked < static_cast<int>(checks) && i < 50 * checks; ++i) {
    planning_problems::Generated g = planning_problems::generate(seed + 1000, i, clearance, 0.5);
    g.spec.lattice_table = lattice;
    const auto check = planning_problems::compareWithUniformCost(domains.at(g.domain), g, *methods[0]);
    if (!check) continue;
    ++checked;
    if (std::abs(check->uniform_cost - check->astar.cost) <= 1e-9 * std::max(1.0, check->uniform_cost)) ++equal;
    else std::printf("small problem %u: uniform-cost search %.9f, A* %.9f\n", i, check->uniform_cost, check->astar.cost);
  }
  std::printf("\nA* = uniform-cost search on %d of %d small problems; greedy's cost / A*'s: median %.2f, worst %.2f\n",
              equal, checked, median(greedy_ratios), worst_ratio);
  return equal == checked ? 0 : 1;
}
