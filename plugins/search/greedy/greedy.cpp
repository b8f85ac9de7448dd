// Greedy best-first: expands the state that looks nearest the goal (lowest heuristic). Fast,
// and its plans are valid, but not the cheapest.
#include "best_first.hpp"

namespace {
class Greedy final : public skillforge::SearchMethod {
 public:
  static skillforge::SettingsSchema schema() { return {}; }
  explicit Greedy(const skillforge::SearchMethodContext&) {}
  skillforge::SearchResult solve(skillforge::SearchProblem& problem, const skillforge::SearchLimits& limits) override {
    return skillforge::search::bestFirst(problem, limits, {false});
  }
};
}  // namespace

SKILLFORGE_SEARCH_PLUGIN(Greedy, "greedy", "1.0.0", "Greedy best-first (f = h): quick, valid, not the cheapest")
