// A generic search problem and the search methods (A*, greedy, ...) that solve it.
// States are handles the problem owns, so a method allocates nothing per node of its own
// beyond its bookkeeping.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "skillforge/settings.hpp"
#include "skillforge/version.hpp"

namespace skillforge {

using StateId = std::uint32_t;
using ActionId = std::uint32_t;

struct Successor {
  StateId state;
  ActionId action;
  double cost;  // > 0
};

class SKILLFORGE_EXPORT SearchProblem {
 public:
  virtual ~SearchProblem() = default;
  virtual StateId initial() = 0;
  // Appends the successors of `state` to `out`.
  virtual void successors(StateId state, std::vector<Successor>& out) = 0;
  // An estimate of the cost from `state` to a goal.
  virtual double heuristic(StateId state) = 0;
  virtual bool isGoal(StateId state) = 0;
  // States with equal keys are the same state at the problem's resolution.
  virtual std::uint64_t key(StateId state) = 0;
};

struct SearchLimits {
  std::size_t max_expansions = 100000;
  double max_time_s = 1.0;
};

struct SearchResult {
  bool reached_goal = false;     // false: cut off by a limit; the path leads to the expanded
                                 // state of lowest heuristic (nearest the goal)
  std::vector<StateId> states;   // from the initial state on
  std::vector<ActionId> actions; // actions[i] leads from states[i] to states[i + 1]
  double cost = 0;
  std::size_t expansions = 0;
};

struct SearchMethodContext {
  const Settings& settings;
};

class SKILLFORGE_EXPORT SearchMethod {
 public:
  virtual ~SearchMethod() = default;
  virtual SearchResult solve(SearchProblem& problem, const SearchLimits& limits) = 0;
};

}  // namespace skillforge
