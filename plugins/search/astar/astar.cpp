// A*: expands the state of lowest cost so far + heuristic. With a heuristic that never
// overestimates, the first goal it expands is reached by a cheapest plan. weight > 1 makes it
// weighted A*: fewer expansions, a plan at most `weight` times as costly as the cheapest.
#include "best_first.hpp"

namespace {
class AStar final : public skillforge::SearchMethod {
 public:
  static skillforge::SettingsSchema schema() {
    return {{"weight", skillforge::Value(1.0), "f = g + weight * h: 1 finds the cheapest plan; more is quicker", 1, 100}};
  }
  explicit AStar(const skillforge::SearchMethodContext& c) : weight_(c.settings.real("weight")) {}
  skillforge::SearchResult solve(skillforge::SearchProblem& problem, const skillforge::SearchLimits& limits) override {
    return skillforge::search::bestFirst(problem, limits, {true, weight_});
  }

 private:
  double weight_;
};
}  // namespace

SKILLFORGE_SEARCH_PLUGIN(AStar, "astar", "1.0.0", "A* (f = g + h), cheapest plan with an admissible heuristic")
