// Seeded random planning problems (issue #21's generator): random starts and goals on the
// field, 0-4 obstacles anywhere on it, domains I and II, tolerance 0.1 m / 10 deg, adaptive tolerance off,
// a hard obstacle clearance. bench/planner_problems and the planning tests share it, so what
// the benchmark times is what the tests check.
#pragma once

#include <cmath>
#include <optional>
#include <queue>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "planning/planning_problem.hpp"

namespace skillforge::planning_problems {

struct Generated {
  std::string domain;  // "domain_I.cfg" or "domain_II.cfg"
  kernel::PlanningSpec spec;
  double distance_m = 0;  // start to goal
};

// Problem `index` of the set made from `seed`; goals at most `max_distance_m` from the start
// (0: anywhere on the field).
inline Generated generate(unsigned seed, unsigned index, double clearance_m, double max_distance_m) {
  std::mt19937_64 rng(seed * 1000003ULL + index);
  std::uniform_real_distribution<double> x(-7, 7), y(-4.5, 4.5), heading(-180, 180), unit(0, 1);
  Generated g;
  g.domain = index % 2 ? "domain_II.cfg" : "domain_I.cfg";
  kernel::PlanningSpec& s = g.spec;
  s.start = {x(rng), y(rng), heading(rng)};
  do {
    if (max_distance_m <= 0) {
      s.goal = {x(rng), y(rng), heading(rng)};
    } else {
      const double d = 0.3 + unit(rng) * (max_distance_m - 0.3), bearing = heading(rng) * M_PI / 180;
      s.goal = {s.start.x_m + d * std::cos(bearing), s.start.y_m + d * std::sin(bearing), heading(rng)};
    }
  } while (std::abs(s.goal.x_m) > 7 || std::abs(s.goal.y_m) > 4.5);
  const double t = s.goal.theta_deg * M_PI / 180;
  s.ball = {s.goal.x_m + 0.5 * std::cos(t), s.goal.y_m + 0.5 * std::sin(t)};  // as a plan config's default
  s.position_tolerance_m = 0.1;
  s.orientation_tolerance_deg = 10;
  s.adaptive_fraction = 0;
  s.obstacle_clearance_m = clearance_m;
  const int obstacles = static_cast<int>(unit(rng) * 5);
  while (static_cast<int>(s.obstacles.size()) < obstacles) {
    // Anywhere on the field where it does not cover the goal (a start may be inside one).
    const kernel::PlanPoint o{x(rng), y(rng)};
    if (std::hypot(o.x_m - s.goal.x_m, o.y_m - s.goal.y_m) >= std::max(0.3, clearance_m) + s.position_tolerance_m)
      s.obstacles.push_back(o);
  }
  g.distance_m = std::hypot(s.goal.x_m - s.start.x_m, s.goal.y_m - s.start.y_m);
  return g;
}

// Dijkstra over the same problem and keys, without a heuristic: the cheapest cost by brute
// force (infinite if it finds none within max_expansions).
inline double uniformCostSearch(SearchProblem& problem, std::size_t max_expansions = 5000000) {
  using Entry = std::pair<double, StateId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::unordered_map<std::uint64_t, double> best;
  const StateId start = problem.initial();
  open.push({0.0, start});
  best[problem.key(start)] = 0.0;
  std::vector<Successor> next;
  std::size_t expanded = 0;
  while (!open.empty() && expanded < max_expansions) {
    const auto [g, s] = open.top();
    open.pop();
    if (g > best[problem.key(s)]) continue;
    if (problem.isGoal(s)) return g;
    ++expanded;
    next.clear();
    problem.successors(s, next);
    for (const Successor& n : next) {
      const std::uint64_t k = problem.key(n.state);
      const auto it = best.find(k);
      if (it != best.end() && it->second <= g + n.cost) continue;
      best[k] = g + n.cost;
      open.push({g + n.cost, n.state});
    }
  }
  return INFINITY;
}

// A*'s cost beside uniform-cost search's on problem `g` made exact: states the same only when
// they are the same, and the clearance alone (with the soft penalty, up to 1 per state against
// a plan's time of about 0.1, the search without a heuristic would try millions of states
// cheaper than it). Only small problems are compared: a plan of about the reference time (a
// cost near 1), not a long detour out of a start boxed in by the clearance, which uniform-cost
// search cannot afford; for others, nothing.
struct ExactnessCheck {
  SearchResult astar;
  double uniform_cost;
};
inline std::optional<ExactnessCheck> compareWithUniformCost(const kernel::PlanningDomain& domain, Generated g,
                                                           SearchMethod& astar) {
  g.spec.key_position_m = 1e-4;
  g.spec.key_orientation_deg = 1e-3;
  g.spec.obstacle_weight = 0;
  kernel::PlanningProblem for_astar(domain, g.spec), for_ucs(domain, g.spec);
  SearchLimits limits;
  limits.max_expansions = 300000;
  ExactnessCheck check{astar.solve(for_astar, limits), 0};
  if (!check.astar.reached_goal || check.astar.cost > 1.0) return std::nullopt;
  check.uniform_cost = uniformCostSearch(for_ucs, 2000000);
  return check;
}

}  // namespace skillforge::planning_problems
