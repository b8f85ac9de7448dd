// pagmo2's algorithms in the benchmark, made by the same factory the pagmo bridge plugin uses
// (pagmo's default parameters; bounds enforced for CMA-ES), called directly as a pagmo user would.
// The first population holds the box's centre, where every contestant starts, and random points.
#include <cmath>

#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "contestants.hpp"
#include "pagmo_algorithms.hpp"

namespace skillforge::bench {
namespace {

struct BudgetedProblem {
  BudgetedObjective* objective = nullptr;
  pagmo::vector_double lower, upper;
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return {(*objective)(x)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lower, upper}; }
};

unsigned populationFor(const std::string& algorithm, std::size_t n) {
  if (algorithm == "cmaes") return 4u + static_cast<unsigned>(std::floor(3 * std::log(static_cast<double>(n))));
  if (algorithm == "sa_corana") return 1u;
  return 20u;
}

void runPagmo(const std::string& algorithm, std::size_t budget, const RunInput& in) {
  BudgetedProblem udp{&in.objective, {}, {}};
  for (const auto& p : in.problem.space()) {
    udp.lower.push_back(p.lower);
    udp.upper.push_back(p.upper);
  }
  const pagmo::problem problem(udp);
  const std::size_t n = udp.lower.size();
  try {
    for (std::uint64_t attempt = 0;; ++attempt) {
      const auto seed = [&](std::uint64_t k) {
        return static_cast<unsigned>(splitMix64(in.seed + kSplitMix64Increment * (2 * attempt + k)) >> 32);
      };
      pagmo::population pop(problem, 0u, seed(0));
      if (attempt == 0) pop.push_back(initialPoint(in.problem.space()));
      while (pop.size() < populationFor(algorithm, n)) pop.push_back(pop.random_decision_vector());
      const std::size_t before = in.objective.used();
      skillforge::optimizers::makePagmoAlgorithm(algorithm, seed(1), n, budget).evolve(pop);
      if (in.objective.used() == before) return;  // cannot happen with these algorithms; never spin
    }
  } catch (const BudgetSpent&) {
  }
}

}  // namespace

std::vector<Contestant> pagmoContestants() {
  std::vector<Contestant> out;
  for (const std::string algorithm : {"cmaes", "sa_corana", "sga", "pso", "de"}) {
    const std::string settings = algorithm == "cmaes"       ? "pagmo defaults, popSize 4 + 3 ln n, force_bounds"
                                 : algorithm == "sa_corana" ? "pagmo defaults, bin_size sized so one schedule is the budget"
                                                            : "pagmo defaults, popSize 20";
    out.push_back({"pagmo:" + algorithm, "pagmo2", settings,
                   [algorithm](const RunInput& in) { runPagmo(algorithm, in.objective.remaining(), in); }});
  }
  return out;
}

}  // namespace skillforge::bench
