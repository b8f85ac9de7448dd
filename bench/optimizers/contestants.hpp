// The algorithms of the optimizer benchmark: SkillForge's plugins (loaded as plugins, through the
// kernel, as a user's run loads them), pagmo2's and NLopt's. Each spends exactly the budget: a
// run that stops early restarts from a random point with a new seed until it is spent.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "budgeted_objective.hpp"

namespace skillforge::bench {

struct RunInput {
  const kernel::BenchmarkProblem& problem;
  BudgetedObjective& objective;
  std::uint64_t seed;
};

struct Contestant {
  std::string name;     // as the tables show it, e.g. "sf:cmaes", "pagmo:cmaes", "nlopt:bobyqa"
  std::string library;  // "SkillForge", "pagmo2", "NLopt"
  std::string settings; // what it ran with, for the docs
  std::function<void(const RunInput&)> run;  // spends the objective's budget
};

// `plugin_dir` holds SkillForge's optimizer plugins; `overrides` ("sf:cmaes.sigma0=2") change
// their benchmark settings.
std::vector<Contestant> skillforgeContestants(const std::string& plugin_dir, const std::vector<std::string>& overrides);
std::vector<Contestant> pagmoContestants();   // empty when built without pagmo2
std::vector<Contestant> nloptContestants();   // empty when built without NLopt

}  // namespace skillforge::bench
