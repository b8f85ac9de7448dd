// A generic search problem and the search methods (A*, greedy, ...) that solve it.
// States are handles the problem owns, so a method allocates nothing per node of its own
// beyond its bookkeeping.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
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
  // The start. A search may call it again to start over; the states it made stay valid.
  virtual StateId initial() = 0;
  // Appends the successors of `state` to `out`.
  virtual void successors(StateId state, std::vector<Successor>& out) = 0;
  // An estimate of the cost from `state` to a goal.
  virtual double heuristic(StateId state) = 0;
  virtual bool isGoal(StateId state) = 0;
  // States with equal keys are the same state at the problem's resolution.
  virtual std::uint64_t key(StateId state) = 0;
};

// Expansions decide where a search stops, so the same problem gives the same plan on any
// machine; wall-clock time is an optional safety net (infinite: none).
struct SearchLimits {
  std::size_t max_expansions = 100000;
  double max_time_s = std::numeric_limits<double>::infinity();
};

// Why a search stopped.
enum class SearchStop : std::uint8_t {
  Goal,           // it reached the goal
  Expansions,     // max_expansions ran out
  Time,           // max_time_s ran out
  Exhausted,      // every reachable state was expanded: the goal is unreachable
};

struct SearchResult {
  bool reached_goal = false;     // false: stopped before the goal; the path leads to the
                                 // expanded state of lowest heuristic (nearest the goal)
  std::vector<StateId> states;   // from the initial state on
  std::vector<ActionId> actions; // actions[i] leads from states[i] to states[i + 1]
  double cost = 0;
  std::size_t expansions = 0;
  SearchStop stop = SearchStop::Exhausted;
  // The plan costs at most this many times the cheapest (1: the cheapest; infinite: unknown,
  // as for greedy search). Anytime searches report the bound they proved within the budget.
  double suboptimality_bound = std::numeric_limits<double>::infinity();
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
