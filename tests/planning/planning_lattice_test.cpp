// The lattice table's bound (plan_lattice_table.hpp): never above the cheapest cost that an
// exhaustive uniform-cost search finds from sampled states near and beyond the table, A* with
// it as cheap as uniform-cost search on generated problems, the same plan each time, and no
// table for a domain that is no lattice.
#include <cmath>
#include <random>

#include "cli_expect.hpp"
#include "planning_problems.hpp"
#include "search_plugin.hpp"

namespace skillforge::test {
namespace {

using namespace skillforge::kernel;
namespace fs = std::filesystem;

std::string domainFile(const std::string& name) { return std::string(kSourceDir) + "/domains/" + name; }

// Goal at the origin facing `goal_deg`, the ball 0.5 m ahead of it, states the same only when
// they are, no obstacles: what the table claims to bound.
PlanningSpec nearGoal(const PlanPose& start, double goal_deg, std::optional<std::size_t> previous, double switch_cost) {
  PlanningSpec spec;
  spec.start = start;
  spec.start_previous = previous;
  spec.goal = {0, 0, goal_deg};
  spec.ball = {0.5 * std::cos(goal_deg * M_PI / 180), 0.5 * std::sin(goal_deg * M_PI / 180)};
  spec.position_tolerance_m = 0.1;
  spec.orientation_tolerance_deg = 10;
  spec.key_position_m = 1e-4;
  spec.key_orientation_deg = 1e-3;
  spec.switch_cost_s = switch_cost;
  spec.lattice_table = true;
  return spec;
}

class LatticeBound : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(LatticeBound, NeverExceedsTheCheapestCostFromSampledStates) {
  const auto [file, switch_cost] = GetParam();
  const PlanningDomain domain = PlanningDomain::read(domainFile(file));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0, 1), heading(-180, 180);
  int checked = 0, beyond = 0, tighter = 0;
  for (int sample = 0; sample < 24 && checked < 8; ++sample) {
    // Mostly inside the table (0.12-0.55 m, any heading), and some beyond where a plan first
    // comes near (0.8 m), behind the goal and facing about its way, whose plans are short
    // enough for the exhaustive search.
    const bool far = sample % 3 == 2;
    const double goal_deg = heading(rng), r = far ? 0.82 + 0.12 * unit(rng) : 0.12 + 0.43 * unit(rng);
    const double bearing = far ? goal_deg + 180 + 30 * (unit(rng) - 0.5) : heading(rng);
    const double facing = far ? goal_deg + 40 * (unit(rng) - 0.5) : heading(rng);
    const PlanPose start{r * std::cos(bearing * M_PI / 180), r * std::sin(bearing * M_PI / 180), facing};
    const int last = far ? static_cast<int>(domain.index("Front")) : static_cast<int>(unit(rng) * double(domain.actions.size() + 1)) - 1;
    const PlanningSpec spec = nearGoal(start, goal_deg, last < 0 ? std::nullopt : std::optional<std::size_t>(last), switch_cost);
    PlanningProblem problem(domain, spec), ucs(domain, spec);
    ASSERT_TRUE(problem.hasLatticeTable());
    const double cheapest = planning_problems::uniformCostSearch(ucs, 1000000);
    if (!std::isfinite(cheapest)) continue;  // too far for the exhaustive search
    const StateId s = problem.initial();
    const double bound = problem.latticeBound_s(problem.state(s)) / problem.referenceTime_s();
    EXPECT_LE(bound, cheapest + 1e-12) << "sample " << sample << " from (" << start.x_m << ", " << start.y_m << ", "
                                       << start.theta_deg << ")";
    EXPECT_LE(problem.heuristic(s), cheapest + 1e-12);
    PlanningSpec plain = spec;
    plain.lattice_table = false;
    PlanningProblem without(domain, plain);
    tighter += problem.heuristic(s) > without.heuristic(without.initial()) + 1e-9;
    beyond += far;
    ++checked;
  }
  EXPECT_GE(checked, 8);
  EXPECT_GE(beyond, 1);         // the entry regions were used, not only the table's cells
  EXPECT_GE(tighter, checked / 2);  // and the table says more than the bound without it
}

INSTANTIATE_TEST_SUITE_P(Planning, LatticeBound,
                         ::testing::Combine(::testing::Values("domain_I.cfg", "domain_II.cfg"), ::testing::Values(0.0, 1.0)));

TEST(LatticeTable, AStarWithItIsAsCheapAsUniformCostSearchAndTheSameEachTime) {
  PluginRegistry registry({fs::path(kPluginDir)});
  const auto astar = searchPlugin(registry, "astar");
  int checked = 0;
  for (unsigned i = 0; checked < 4 && i < 200; ++i) {  // the exactness test's problems (planning_clearance_test)
    planning_problems::Generated g = planning_problems::generate(7, i, 0.3, 0.5);
    g.spec.lattice_table = true;
    const PlanningDomain domain = PlanningDomain::read(domainFile(g.domain));
    const auto check = planning_problems::compareWithUniformCost(domain, g, *astar);
    if (!check) continue;
    EXPECT_NEAR(check->astar.cost, check->uniform_cost, 1e-9) << "problem " << i;
    // Again, the table now made: the same plan, the same expansions.
    const auto again = planning_problems::compareWithUniformCost(domain, g, *astar);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->astar.actions, check->astar.actions);
    EXPECT_EQ(again->astar.expansions, check->astar.expansions);
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

TEST(LatticeTable, ADomainWhoseWalksTurnHasNone) {
  // The calibrated domains' walks turn a little: their headings are no lattice.
  const PlanningDomain domain = PlanningDomain::read(domainFile("domain_II_simbody.cfg"));
  PlanningSpec spec = nearGoal({1, 0, 0}, 0, std::nullopt, 0);
  PlanningProblem problem(domain, spec);
  EXPECT_FALSE(problem.hasLatticeTable());
  EXPECT_EQ(LatticeTable::headingUnit(PlanningDomain::read(domainFile("domain_I.cfg"))), 8.0);
}

}  // namespace
}  // namespace skillforge::test
