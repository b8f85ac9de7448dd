// Anytime A*: a first plan quickly by weighted A* (f = g + w h, its cost at most w times the
// cheapest), then searches again with smaller weights while the expansion budget lasts, each
// pruning what cannot beat the plan in hand, down to w = 1 (the cheapest plan). It restarts
// rather than repairing as ARA* does: on planning lattices restarting weighted A* finds better
// plans sooner (Richter, Thayer and Ruml, "The joy of forgetting", ICAPS 2010). The result
// reports the bound it proved: the weight of the last search that ran to its end.
#include <algorithm>

#include "best_first.hpp"

namespace {
class AnytimeAStar final : public skillforge::SearchMethod {
 public:
  static skillforge::SettingsSchema schema() {
    return {{"initialWeight", skillforge::Value(3.0), "the first search's weight (its plan costs at most this x the cheapest)", 1, 100},
            {"weightStep", skillforge::Value(0.5), "how much the weight falls from one search to the next", 0.01, 100}};
  }
  explicit AnytimeAStar(const skillforge::SearchMethodContext& c)
      : initial_(c.settings.real("initialWeight")), step_(c.settings.real("weightStep")) {}

  skillforge::SearchResult solve(skillforge::SearchProblem& problem, const skillforge::SearchLimits& limits) override {
    using skillforge::search::bestFirst;
    skillforge::SearchLimits left = limits;
    skillforge::SearchResult best;
    std::size_t spent = 0;
    for (double w = initial_;; w = std::max(1.0, w - step_)) {
      skillforge::search::BestFirstOptions options{true, w};
      if (best.reached_goal) options.prune_at = best.cost;
      skillforge::SearchResult r = bestFirst(problem, left, options);
      spent += r.expansions;
      const skillforge::SearchStop stop = r.stop;
      // A plan found was pruned at the old cost, so it is cheaper; without one, the nearest so far.
      const bool proved = best.reached_goal && !r.reached_goal && stop == skillforge::SearchStop::Exhausted;
      if (r.reached_goal || !best.reached_goal) best = std::move(r);
      if (proved) best.suboptimality_bound = 1;  // every state that could lead to a cheaper plan was expanded
      best.expansions = spent;
      if (stop == skillforge::SearchStop::Expansions || stop == skillforge::SearchStop::Time) {
        if (best.reached_goal) best.stop = skillforge::SearchStop::Goal;
        break;
      }
      if (w <= 1.0 || stop == skillforge::SearchStop::Exhausted) break;  // the cheapest, or nothing to find
      left.max_expansions = limits.max_expansions - spent;
    }
    return best;
  }

 private:
  double initial_, step_;
};
}  // namespace

SKILLFORGE_SEARCH_PLUGIN(AnytimeAStar, "arastar", "1.0.0",
                         "anytime A*: weighted A* with falling weights within the budget, its bound reported")
