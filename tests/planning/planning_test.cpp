// The planning engine and the search plugins: the thesis's normalizations, cheapest plans,
// valid plans, the cut-off's nearest plan, obstacle detours, and bad input.
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "cli_expect.hpp"
#include "planning/plan_job.hpp"
#include "planning_problems.hpp"
#include "run_command.hpp"
#include "search_plugin.hpp"

namespace skillforge::test {
namespace {

using namespace skillforge::kernel;
namespace fs = std::filesystem;

std::string domainFile(const std::string& name) { return std::string(kSourceDir) + "/domains/" + name; }
std::string planConfig(const std::string& name) { return std::string(kSourceDir) + "/configs/" + name; }

// Replays a plan's actions from the start: every one must be allowed where it is taken.
void expectValidPlan(const PlanningDomain& domain, const PlanningSpec& spec, const PlanOutcome& plan) {
  PlanningProblem problem(domain, spec);
  StateId s = problem.initial();
  std::vector<Successor> next;
  for (const std::string& name : plan.actions) {
    const std::size_t a = domain.index(name);
    ASSERT_NE(a, SIZE_MAX) << name;
    ASSERT_TRUE(problem.allowed(problem.state(s), a)) << name << " is not allowed after "
                                                      << problem.state(s).last_action;
    next.clear();
    problem.successors(s, next);
    bool found = false;
    for (const Successor& n : next)
      if (n.action == a) s = n.state, found = true;
    ASSERT_TRUE(found);
  }
  if (plan.reached_goal) EXPECT_TRUE(problem.isGoal(s));
}

TEST(PlanningEquations, MatchTheThesisOnHandComputedValues) {
  EXPECT_DOUBLE_EQ(timeBetweenStates(2.0, 0.5), 4.0);      // eq. 4.3: 2 m at 0.5 m/s
  EXPECT_DOUBLE_EQ(normalizedCost(3.0, 4.0), 0.75);        // eq. 4.4
  EXPECT_DOUBLE_EQ(distanceHeuristic(1.0, 4.0), 0.25);     // eq. 4.5
  EXPECT_DOUBLE_EQ(orientationHeuristic(90.0), 0.5);       // eq. 4.6, worst 180
  EXPECT_DOUBLE_EQ(obstaclePenalty(0.0, 1.0), 1.0);        // eq. 4.7 at the centre
  EXPECT_DOUBLE_EQ(obstaclePenalty(0.5, 1.0), 0.75);       // (1 - 0.25) / 1
  EXPECT_DOUBLE_EQ(obstaclePenalty(1.0, 1.0), 0.0);        // on the radius
  EXPECT_DOUBLE_EQ(obstaclePenalty(1.5, 1.0), 0.0);        // outside
  EXPECT_DOUBLE_EQ(obstaclePenalty(1.0, 2.0), 0.75);       // (4 - 1) / 4
  EXPECT_DOUBLE_EQ(obstaclesPenalty({0, 0}, {{0.5, 0}, {0, -0.5}, {3, 3}}, 1.0), 1.5);  // eq. 4.8
  EXPECT_DOUBLE_EQ(headingDifference(170, -170), 20.0);
}

class SmallProblems : public ::testing::TestWithParam<std::tuple<PlanPose, std::vector<PlanPoint>>> {};

TEST_P(SmallProblems, AStarFindsTheCheapestPlan) {
  PluginRegistry registry({fs::path(kPluginDir)});
  const PlanningDomain domain = PlanningDomain::read(domainFile("domain_II.cfg"));
  PlanningSpec spec;
  spec.start = {0, 0, 0};
  spec.ball = {5, 0};
  spec.goal = std::get<0>(GetParam());
  spec.obstacles = std::get<1>(GetParam());
  spec.position_tolerance_m = 0.05;
  spec.orientation_tolerance_deg = 5;
  spec.key_position_m = 1e-4;  // states are the same only when they are the same
  spec.key_orientation_deg = 1e-3;
  PlanningProblem for_astar(domain, spec), for_ucs(domain, spec);
  SearchLimits limits;
  limits.max_expansions = 2000000;
  limits.max_time_s = 60;
  const SearchResult astar = searchPlugin(registry, "astar")->solve(for_astar, limits);
  ASSERT_TRUE(astar.reached_goal);
  EXPECT_NEAR(astar.cost, planning_problems::uniformCostSearch(for_ucs), 1e-9);
  const SearchResult greedy = searchPlugin(registry, "greedy")->solve(for_astar, limits);
  ASSERT_TRUE(greedy.reached_goal);
  EXPECT_GE(greedy.cost, astar.cost - 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    Planning, SmallProblems,
    ::testing::Values(std::make_tuple(PlanPose{0.3, 0.0, 0.0}, std::vector<PlanPoint>{}),
                      std::make_tuple(PlanPose{0.2, 0.24, 32.0}, std::vector<PlanPoint>{}),
                      std::make_tuple(PlanPose{-0.16, 0.12, -16.0}, std::vector<PlanPoint>{}),
                      std::make_tuple(PlanPose{0.4, 0.0, 0.0}, std::vector<PlanPoint>{{0.2, 0.05}})));

// switchCost: a change of action costs that many seconds more. A*'s plan is still the cheapest
// (the heuristic never counts a switch), and it changes action no more often than without.
TEST(PlanningSwitchCost, AStarStaysCheapestAndChangesActionLess) {
  PluginRegistry registry({fs::path(kPluginDir)});
  const PlanningDomain domain = PlanningDomain::read(domainFile("domain_II.cfg"));
  const auto changes = [](const SearchResult& r) {
    int n = 0;
    for (std::size_t i = 1; i < r.actions.size(); ++i) n += r.actions[i] != r.actions[i - 1];
    return n;
  };
  int fewer = 0;
  for (const PlanPose goal : {PlanPose{0.3, 0.24, 32.0}, PlanPose{0.4, -0.24, -16.0}, PlanPose{-0.16, 0.24, 16.0}}) {
    PlanningSpec spec;
    spec.start = {0, 0, 0};
    spec.ball = {5, 0};
    spec.goal = goal;
    spec.position_tolerance_m = 0.05;
    spec.orientation_tolerance_deg = 5;
    spec.key_position_m = 1e-4;
    spec.key_orientation_deg = 1e-3;
    SearchLimits limits;
    limits.max_expansions = 2000000;
    limits.max_time_s = 60;
    PlanningProblem plain(domain, spec);
    const SearchResult without = searchPlugin(registry, "astar")->solve(plain, limits);
    spec.switch_cost_s = 2.0;
    PlanningProblem for_astar(domain, spec), for_ucs(domain, spec);
    const SearchResult with = searchPlugin(registry, "astar")->solve(for_astar, limits);
    ASSERT_TRUE(without.reached_goal && with.reached_goal);
    EXPECT_NEAR(with.cost, planning_problems::uniformCostSearch(for_ucs), 1e-9);
    EXPECT_LE(changes(with), changes(without));
    fewer += changes(with) < changes(without);
  }
  EXPECT_GE(fewer, 1);  // on these goals it matters at least once
}

class ThesisExperiments : public ::testing::TestWithParam<std::tuple<int, std::string>> {};

TEST_P(ThesisExperiments, PlansRespectPreviousActionsAndPreconditionsAndReachTheGoal) {
  const auto [experiment, search] = GetParam();
  const auto dir = testDir();
  std::string text = readFile(planConfig("plan_exp" + std::to_string(experiment) + ".cfg"));
  text.replace(text.find("\"astar\""), 7, search == "astar_w3" ? "\"astar\"; weight = 3.0" : "\"" + search + "\"");
  const std::string domain = std::string(kSourceDir) + "/domains/";
  text.replace(text.find("../domains/"), 11, domain);
  const auto file = writeConfig(dir, "plan.cfg", text);
  PluginRegistry registry({fs::path(kPluginDir)});
  const PlanJob job(file, registry);
  const PlanOutcome plan = job.plan();
  EXPECT_TRUE(plan.reached_goal);
  expectValidPlan(job.domain(), job.spec(), plan);
  // Where a detour exists (obstacle setups A and B), the plan keeps clear of the obstacles.
  if (search != "greedy")  // greedy looks at the heuristic only: the penalties do not steer it
    for (const PlanPose& p : plan.poses)
      for (const PlanPoint& o : job.spec().obstacles)
        EXPECT_GE(std::hypot(p.x_m - o.x_m, p.y_m - o.y_m), 0.3) << "at (" << p.x_m << ", " << p.y_m << ")";
}

INSTANTIATE_TEST_SUITE_P(Planning, ThesisExperiments,
                         ::testing::Combine(::testing::Values(1, 2, 3, 4, 5),
                                            ::testing::Values("astar", "astar_w3", "greedy")));

// Records what a search method expands, to check what it answers when cut off.
class Recorder final : public SearchProblem {
 public:
  explicit Recorder(PlanningProblem& inner) : inner_(inner) {}
  StateId initial() override { return inner_.initial(); }
  void successors(StateId s, std::vector<Successor>& out) override {
    expanded_h.push_back(inner_.heuristic(s));
    inner_.successors(s, out);
  }
  double heuristic(StateId s) override { return inner_.heuristic(s); }
  bool isGoal(StateId s) override { return inner_.isGoal(s); }
  std::uint64_t key(StateId s) override { return inner_.key(s); }
  std::vector<double> expanded_h;

 private:
  PlanningProblem& inner_;
};

TEST(PlanningCutOff, ReturnsThePlanToTheExpandedStateNearestTheGoal) {
  PluginRegistry registry({fs::path(kPluginDir)});
  const PlanningDomain domain = PlanningDomain::read(domainFile("domain_II.cfg"));
  PlanningSpec spec;
  spec.start = {-3.8, 0, 0};
  spec.ball = {4, 0};
  spec.goal = {3.5, 0, 0};
  PlanningProblem problem(domain, spec);
  Recorder recorder(problem);
  SearchLimits limits;
  limits.max_expansions = 10;  // a straight walk there takes about 26
  const SearchResult r = searchPlugin(registry, "astar")->solve(recorder, limits);
  EXPECT_FALSE(r.reached_goal);
  EXPECT_EQ(r.expansions, 10u);
  ASSERT_FALSE(recorder.expanded_h.empty());
  const double nearest = *std::min_element(recorder.expanded_h.begin(), recorder.expanded_h.end());
  EXPECT_LE(problem.heuristic(r.states.back()), nearest + 1e-12);
  EXPECT_LT(problem.heuristic(r.states.back()), problem.heuristic(r.states.front()));
}

TEST(PlanCommand, PrintsThePlanAsJsonAndDrawsIt) {
  const auto dir = testDir();
  const auto r = runSkillforge("plan '" + planConfig("plan_exp2.cfg") + "' --json --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plan = nlohmann::json::parse(r.out);
  EXPECT_TRUE(plan["reached_goal"].get<bool>());
  EXPECT_GT(plan["actions"].size(), 10u);
  EXPECT_GT(plan["predicted_duration_s"].get<double>(), 20.0);
  for (const char* key : {"x", "y", "theta_deg"}) EXPECT_TRUE(plan["final_pose"][key].is_number());
  EXPECT_GT(plan["expanded"].get<int>(), 0);
  EXPECT_TRUE(plan["planning_time_ms"].is_number());
  const std::string svg = readFile(dir / "trajectory.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '\n') > 20, true);
}

TEST(PlanCommand, AnUnreachableGoalIsReportedWithTheNearestPlan) {
  const auto dir = testDir();
  writeConfig(dir, "turns.cfg", "ActionsDescription = ( (\"Turn\", [], [], 0.3, 0.0, 0.0, 20.0) );\n");
  const auto file = writeConfig(dir, "plan.cfg",
      "domain = \"turns.cfg\";\nstart = { x = 0.0; y = 0.0; theta = 0.0; };\ngoal = { x = 2.0; y = 0.0; theta = 60.0; };\n");
  const auto r = runSkillforge("plan '" + file + "' --json --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plan = nlohmann::json::parse(r.out);
  EXPECT_FALSE(plan["reached_goal"].get<bool>());
  EXPECT_NEAR(plan["final_pose"]["theta_deg"].get<double>(), 60.0, 15.0);  // as near as it can get
  EXPECT_NE(plan["stop_reason"].get<std::string>().find("no sequence of the domain's actions reaches the goal"), std::string::npos);
}

struct BadDomain {
  std::string name, domain, message;
};
class BadDomains : public ::testing::TestWithParam<BadDomain> {};

TEST_P(BadDomains, AreOneLineWithTheFileAndLine) {
  const auto dir = testDir();
  writeConfig(dir, "domain.cfg", GetParam().domain);
  const auto file = writeConfig(dir, "plan.cfg",
      "domain = \"domain.cfg\";\nstart = { x = 0.0; y = 0.0; };\ngoal = { x = 1.0; y = 0.0; };\n");
  std::string expected = GetParam().message;
  if (const auto at = expected.find("FILE"); at != std::string::npos) expected.replace(at, 4, (dir / "domain.cfg").string());
  expectOneLineError(runSkillforge("plan '" + file + "'"), 2, {expected});
}

INSTANTIATE_TEST_SUITE_P(
    Planning, BadDomains,
    ::testing::Values(
        BadDomain{"Malformed", "ActionsDescription = ( (\"Front\", [], 1.0, 0.1) );\n", "FILE:1: an action is (ActionName"},
        BadDomain{"UnknownPrevious", "ActionsDescription = (\n  (\"Front\", [\"Walk\"], [], 1.0, 0.1, 0.0, 0.0)\n);\n",
                  "FILE:2: PreviousActions names an unknown action 'Walk' (the actions: Front)"},
        BadDomain{"UnknownPrecondition", "ActionsDescription = (\n  (\"Front\", [], [\"SeesGoal\"], 1.0, 0.1, 0.0, 0.0)\n);\n",
                  "FILE:2: unknown precondition 'SeesGoal' (known: AlignedWBall, HasTheBall)"},
        BadDomain{"NoTime", "ActionsDescription = ( (\"Front\", [], [], 0.0, 0.1, 0.0, 0.0) );\n", "FILE:1: Time must be positive"},
        BadDomain{"NotLibconfig", "ActionsDescription = ( (\"Front\" [], [], 0.0) );\n", "FILE:1:"},
        BadDomain{"HugeStep", "ActionsDescription = (\n  (\"Front\", [], [], 1.0, 1e308, 0.0, 0.0)\n);\n",
                  "FILE:2: DeltaX = 1e+308 is beyond +-30 m for one action"},
        BadDomain{"HugeTurn", "ActionsDescription = ( (\"Turn\", [], [], 1.0, 0.0, 0.0, 720.0) );\n",
                  "FILE:1: DeltaT = 720 is beyond +-360 degrees"}),
    [](const ::testing::TestParamInfo<BadDomain>& info) { return info.param.name; });

TEST(PlanCommand, AGoalInsideAnObstacleIsRefused) {
  const auto dir = testDir();
  const auto file = writeConfig(dir, "plan.cfg",
      "domain = \"" + domainFile("domain_I.cfg") + "\";\nstart = { x = 0.0; y = 0.0; };\n"
      "goal = { x = 2.0; y = 0.0; };\nobstacles = ( [2.1, 0.1] );\n");
  expectOneLineError(runSkillforge("plan '" + file + "'"), 2, {"plan.cfg:3: the goal is inside the obstacle at", "plan.cfg:4"});
}

}  // namespace
}  // namespace skillforge::test
