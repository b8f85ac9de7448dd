// Planning on the generator's problems (tests/support/planning_problems.hpp): A* as cheap as a
// uniform-cost search, no plan nearer an obstacle than its clearance along any segment, a
// start inside the clearance only moving away, the anytime search's bound, and the plan
// command's report and bad input.
#include <cmath>

#include <nlohmann/json.hpp>

#include "cli_expect.hpp"
#include "planning/obstacle_enclosure.hpp"
#include "planning/plan_job.hpp"
#include "planning_problems.hpp"
#include "run_command.hpp"
#include "search_plugin.hpp"

namespace skillforge::test {
namespace {

using namespace skillforge::kernel;
namespace fs = std::filesystem;

std::string domainFile(const std::string& name) { return std::string(kSourceDir) + "/domains/" + name; }

std::vector<PlanPose> posesOf(PlanningProblem& problem, const SearchResult& r) {
  std::vector<PlanPose> poses;
  for (const StateId s : r.states) poses.push_back(problem.state(s).agent);
  return poses;
}

double distanceTo(const PlanPose& p, const PlanPoint& o) { return std::hypot(p.x_m - o.x_m, p.y_m - o.y_m); }

TEST(GeneratedProblems, AStarIsAsCheapAsUniformCostSearch) {
  PluginRegistry registry({fs::path(kPluginDir)});
  const auto astar = searchPlugin(registry, "astar");
  int checked = 0;
  for (unsigned i = 0; checked < 4 && i < 200; ++i) {
    const planning_problems::Generated g = planning_problems::generate(7, i, 0.3, 0.5);
    const auto check = planning_problems::compareWithUniformCost(PlanningDomain::read(domainFile(g.domain)), g, *astar);
    if (!check) continue;
    EXPECT_NEAR(check->astar.cost, check->uniform_cost, 1e-9) << "problem " << i;
    EXPECT_EQ(check->astar.suboptimality_bound, 1.0);
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

TEST(GeneratedProblems, NoPlanPassesNearerAnObstacleThanItsClearanceOnAnySegment) {
  PluginRegistry registry({fs::path(kPluginDir)});
  int segments = 0, near_misses = 0;
  for (unsigned i = 0; i < 20; ++i) {
    planning_problems::Generated g = planning_problems::generate(3, i, 0.3, 2.5);
    g.spec.obstacle_weight = 0;  // without the penalty's wide berth, the clearance is what binds
    // And one in the way, a little off the straight line, unless it would cover start or goal.
    const PlanPoint mid{(g.spec.start.x_m + g.spec.goal.x_m) / 2 + 0.05, (g.spec.start.y_m + g.spec.goal.y_m) / 2 - 0.05};
    if (g.distance_m > 1.0) g.spec.obstacles.push_back(mid);
    const PlanningDomain domain = PlanningDomain::read(domainFile(g.domain));
    for (const char* search : {"astar", "greedy", "arastar"}) {
      PlanningProblem problem(domain, g.spec);
      SearchLimits limits;
      limits.max_expansions = 20000;
      const std::vector<PlanPose> path = posesOf(problem, searchPlugin(registry, search)->solve(problem, limits));
      for (std::size_t k = 0; k + 1 < path.size(); ++k)
        for (const PlanPoint& o : g.spec.obstacles) {
          const double along = segmentDistance({path[k].x_m, path[k].y_m}, {path[k + 1].x_m, path[k + 1].y_m}, o);
          // From a start already inside the clearance, never nearer than where it was.
          EXPECT_GE(along, std::min(0.3, distanceTo(path[k], o)) - 1e-9)
              << search << " on problem " << i << ", segment " << k;
          ++segments;
          near_misses += along < 0.5;
        }
    }
  }
  EXPECT_GT(segments, 200);
  EXPECT_GT(near_misses, 0);  // the clearance was tested where it matters, near obstacles
}

TEST(PlanningClearance, AStartInsideTheClearanceOnlyMovesAway) {
  PluginRegistry registry({fs::path(kPluginDir)});
  const PlanningDomain domain = PlanningDomain::read(domainFile("domain_II.cfg"));
  PlanningSpec spec;
  spec.start = {0, 0, 0};
  spec.goal = {1.5, 0, 0};
  spec.ball = {2, 0};
  spec.obstacles = {{0.15, 0.05}};  // just ahead, inside 0.3 m
  spec.obstacle_clearance_m = 0.3;
  spec.obstacle_weight = 0;
  PlanningProblem problem(domain, spec);
  const SearchResult r = searchPlugin(registry, "astar")->solve(problem, SearchLimits{});
  ASSERT_TRUE(r.reached_goal);
  const std::vector<PlanPose> path = posesOf(problem, r);
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    EXPECT_GE(distanceTo(path[k + 1], spec.obstacles[0]), std::min(0.3, distanceTo(path[k], spec.obstacles[0])) - 1e-9);
  EXPECT_GE(pathClearance(path, spec.obstacles), 0.15 - 1e-9);  // never nearer than it started
  // Without the clearance the cheapest plan walks straight past it, nearer.
  spec.obstacle_clearance_m = 0;
  PlanningProblem free(domain, spec);
  const SearchResult straight = searchPlugin(registry, "astar")->solve(free, SearchLimits{});
  EXPECT_LT(pathClearance(posesOf(free, straight), spec.obstacles), 0.15);
}

TEST(AnytimeSearch, BoundsItsFirstPlanAndEndsAtTheCheapest) {
  PluginRegistry registry({fs::path(kPluginDir)});
  const PlanningDomain domain = PlanningDomain::read(domainFile("domain_II.cfg"));
  PlanningSpec spec;
  spec.start = {-3.8, 0, 0};
  spec.goal = {-1.0, 1.0, 0};
  spec.ball = {-0.5, 1.0};
  PlanningProblem for_astar(domain, spec), for_anytime(domain, spec), for_short(domain, spec);
  const SearchResult astar = searchPlugin(registry, "astar")->solve(for_astar, SearchLimits{});
  const SearchResult anytime = searchPlugin(registry, "arastar")->solve(for_anytime, SearchLimits{});
  ASSERT_TRUE(astar.reached_goal && anytime.reached_goal);
  EXPECT_EQ(anytime.suboptimality_bound, 1.0);  // the budget sufficed to prove it the cheapest
  EXPECT_NEAR(anytime.cost, astar.cost, 1e-9);
  SearchLimits tight;
  tight.max_expansions = astar.expansions / 4;  // too few for A*, enough for a weighted first plan
  const SearchResult first = searchPlugin(registry, "arastar")->solve(for_short, tight);
  ASSERT_TRUE(first.reached_goal);
  EXPECT_GT(first.suboptimality_bound, 1.0);
  EXPECT_LE(first.cost, first.suboptimality_bound * astar.cost + 1e-9);
  EXPECT_LE(first.expansions, tight.max_expansions);
}

std::string planFile(const fs::path& dir, const std::string& extra) {
  return writeConfig(dir, "plan.cfg",
                     "domain = \"" + domainFile("domain_II.cfg") + "\";\nstart = { x = 0.0; y = 0.0; };\n"
                     "goal = { x = 1.5; y = 0.0; };\n" + extra);
}

TEST(PlanCommand, ReportsCostClearanceAndTheToleranceUsed) {
  const auto dir = testDir();
  const auto r = runSkillforge("plan '" + planFile(dir, "obstacles = ( [0.7, 0.5] );\nobstacleClearance = 0.3;\n") +
                               "' --json --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plan = nlohmann::json::parse(r.out);
  ASSERT_TRUE(plan["reached_goal"].get<bool>());
  EXPECT_EQ(plan["stop_reason"], "");
  EXPECT_GT(plan["cost"].get<double>(), 0);
  EXPECT_EQ(plan["suboptimality_bound"].get<double>(), 1.0);
  EXPECT_GE(plan["clearance_m"].get<double>(), 0.3 - 1e-9);
  EXPECT_NEAR(plan["position_tolerance_m"].get<double>(), 0.2, 1e-12);  // 0.05 x 1.5 m is less
  EXPECT_NEAR(plan["orientation_tolerance_deg"].get<double>(), 15.0, 1e-12);
  EXPECT_GE(plan["setup_ms"].get<double>(), 0);
  EXPECT_GE(plan["planning_time_ms"].get<double>(), 0);
}

// A cut-off search names the limit to raise, in JSON and in text (an unreachable goal's reason:
// PlanCommand.AnUnreachableGoalIsReportedWithTheNearestPlan).
TEST(PlanCommand, ASearchCutOffByItsLimitSaysWhich) {
  const auto dir = testDir();
  const auto cut = runSkillforge("plan '" + planFile(dir, "limits = { maxExpansions = 3; };\n") + "' --json --out '" + dir.string() + "'");
  ASSERT_EQ(cut.exit_code, 0) << cut.err;
  EXPECT_NE(nlohmann::json::parse(cut.out)["stop_reason"].get<std::string>().find("limits.maxExpansions = 3 ran out"),
            std::string::npos);
  const auto told = runSkillforge("plan '" + (dir / "plan.cfg").string() + "' --out '" + dir.string() + "'");  // as text
  ASSERT_EQ(told.exit_code, 0) << told.err;
  EXPECT_NE(told.out.find("stopped             limits.maxExpansions = 3 ran out before the goal; raise it"), std::string::npos)
      << told.out;
}

TEST(PlanCommand, ANegativeClearanceIsRefused) {
  const auto dir = testDir();
  expectOneLineError(runSkillforge("plan '" + planFile(dir, "obstacleClearance = -0.1;\n") + "'"), 2,
                     {"plan.cfg:4", "obstacleClearance"});
}

TEST(PlanCommand, AGoalInsideTheClearanceIsRefused) {
  const auto dir = testDir();
  expectOneLineError(runSkillforge("plan '" + planFile(dir, "obstacles = ( [1.5, 0.4] );\nobstacleClearance = 0.5;\n") + "'"), 2,
                     {"plan.cfg:3: the goal is 0.4 m from the obstacle at", "inside obstacleClearance = 0.5 m"});
}

// With a switch cost the problem does not make a state that another at the same pose, allowing
// the same next actions, beats by the switch cost or more. With exact state identity that loses
// nothing: A* with it finds the cost of a uniform-cost search without it, on fewer expansions.
TEST(GeneratedProblems, PruningStatesDominatedUnderASwitchCostLosesNoPlan) {
  PluginRegistry registry({fs::path(kPluginDir)});
  const auto astar = searchPlugin(registry, "astar");
  int checked = 0;
  for (unsigned i = 0; checked < 6 && i < 200; ++i) {
    planning_problems::Generated g = planning_problems::generate(11, i, 0.3, 0.5);
    g.spec.switch_cost_s = 0.5;
    g.spec.key_position_m = 1e-4, g.spec.key_orientation_deg = 1e-3, g.spec.obstacle_weight = 0;
    const PlanningDomain domain = PlanningDomain::read(domainFile(g.domain));
    PlanningProblem pruned(domain, g.spec);
    SearchLimits limits;
    limits.max_expansions = 300000;
    const SearchResult with = astar->solve(pruned, limits);
    if (!with.reached_goal || with.cost > 1.0) continue;
    g.spec.prune_dominated = false;
    PlanningProblem whole(domain, g.spec), for_ucs(domain, g.spec);
    const SearchResult without = astar->solve(whole, limits);
    EXPECT_NEAR(with.cost, planning_problems::uniformCostSearch(for_ucs, 2000000), 1e-9) << "problem " << i;
    EXPECT_NEAR(with.cost, without.cost, 1e-9) << "problem " << i;
    EXPECT_LE(with.expansions, without.expansions) << "problem " << i;
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

// Four obstacles round (3, 0), 0.5 m from it and 0.71 m from each other.
const std::vector<PlanPoint> kRing = {{3.0, 0.5}, {3.0, -0.5}, {3.5, 0.0}, {2.5, 0.0}};

TEST(ObstacleEnclosure, ClearancesThatOverlapAllRoundTheGoalEncloseIt) {
  const Enclosure e = findEnclosure({0, 0}, {3, 0}, 0.2, kRing, 0.45);
  EXPECT_TRUE(e.enclosed);
  EXPECT_EQ(e.ring.size(), 4u);
  // The other way round: a start inside the ring, the goal outside.
  EXPECT_TRUE(findEnclosure({3, 0}, {0, 0}, 0.2, kRing, 0.45).enclosed);
}

TEST(ObstacleEnclosure, AGapOrAGoalRegionReachingOutIsNoEnclosure) {
  // 0.34 m each leaves gaps of 0.71 - 0.68 = 0.03 m between the discs: a path of the plane passes.
  EXPECT_FALSE(findEnclosure({0, 0}, {3, 0}, 0.2, kRing, 0.34).enclosed);
  // Start and goal in the same pocket; a goal region reaching past the ring.
  EXPECT_FALSE(findEnclosure({3.05, 0.0}, {2.95, 0.0}, 0.05, kRing, 0.45).enclosed);
  EXPECT_FALSE(findEnclosure({0, 0}, {3, 0}, 1.0, kRing, 0.45).enclosed);
  // Three in a row overlap but ring nothing; two clusters apart; no clearance.
  EXPECT_FALSE(findEnclosure({0, 0}, {3, 0.6}, 0.1, {{2.5, 0.0}, {3.0, 0.0}, {3.5, 0.0}}, 0.45).enclosed);
  EXPECT_FALSE(findEnclosure({0, 0}, {3, 0}, 0.2, {{3.0, 0.5}, {3.5, 0.0}, {3.0, -3.5}, {2.5, -3.0}}, 0.45).enclosed);
  EXPECT_FALSE(findEnclosure({0, 0}, {3, 0}, 0.2, kRing, 0.0).enclosed);
}

TEST(ObstacleEnclosure, AStartInsideAClearanceIsNeverCalledEnclosed) {
  // It may only move away, and which way it can go is the search's to find.
  EXPECT_FALSE(findEnclosure({3.0, 0.2}, {0, 0}, 0.2, kRing, 0.45).enclosed);
}

// What the search cannot prove (the lattice is unbounded), the set-up does: no expansion, the
// reason in the JSON, exit 0.
TEST(PlanCommand, AnEnclosedGoalIsReportedWithoutASearch) {
  const auto dir = testDir();
  const auto file = writeConfig(dir, "plan.cfg",
                                "domain = \"" + domainFile("domain_II.cfg") + "\";\nstart = { x = 0.0; y = 0.0; };\n"
                                "goal = { x = 3.0; y = 0.0; };\nobstacles = ( [3.0, 0.5], [3.0, -0.5], [3.5, 0.0], [2.5, 0.0] );\n"
                                "obstacleClearance = 0.45;\n");
  const auto r = runSkillforge("plan '" + file + "' --json --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plan = nlohmann::json::parse(r.out);
  EXPECT_FALSE(plan["reached_goal"].get<bool>());
  EXPECT_EQ(plan["expanded"].get<int>(), 0);
  EXPECT_TRUE(plan["actions"].empty());
  EXPECT_NE(plan["stop_reason"].get<std::string>().find("the goal is enclosed: the obstacles at (3, 0.5), (3, -0.5), (3.5, 0), "
                                                        "(2.5, 0) with obstacleClearance = 0.45 m"),
            std::string::npos)
      << plan["stop_reason"];
}

}  // namespace
}  // namespace skillforge::test
