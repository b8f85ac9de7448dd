// A*: expands the state of lowest cost so far + heuristic. With a heuristic that never
// overestimates, the first goal it expands is reached by a cheapest plan.
#include "best_first.hpp"

namespace {
class AStar final : public skillforge::SearchMethod {
 public:
  static skillforge::SettingsSchema schema() { return {}; }
  explicit AStar(const skillforge::SearchMethodContext&) {}
  skillforge::SearchResult solve(skillforge::SearchProblem& problem, const skillforge::SearchLimits& limits) override {
    return skillforge::search::bestFirst<true>(problem, limits);
  }
};
}  // namespace

SKILLFORGE_SEARCH_PLUGIN(AStar, "astar", "1.0.0", "A* (f = g + h), cheapest plan with an admissible heuristic")
