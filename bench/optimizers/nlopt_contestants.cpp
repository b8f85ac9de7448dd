// NLopt's derivative-free algorithms in the benchmark, at NLopt's defaults (initial steps from
// the bounds), from the box's centre, then from random points while budget remains.
#include <nlopt.hpp>

#include "contestants.hpp"

namespace skillforge::bench {
namespace {

double objectiveFor(const std::vector<double>& x, std::vector<double>&, void* data) {
  return (*static_cast<BudgetedObjective*>(data))(x);
}

void runNlopt(nlopt::algorithm algorithm, const RunInput& in) {
  const SearchSpace& space = in.problem.space();
  std::vector<double> lower, upper;
  for (const auto& p : space) {
    lower.push_back(p.lower);
    upper.push_back(p.upper);
  }
  std::vector<double> x = initialPoint(space);
  Random restarts(in.seed);
  while (!in.objective.spent()) {
    nlopt::opt opt(algorithm, static_cast<unsigned>(space.size()));
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_min_objective(objectiveFor, &in.objective);
    opt.set_maxeval(static_cast<int>(in.objective.remaining()));  // never asks past the budget
    nlopt::srand(in.seed + in.objective.used());                     // crs2_lm draws its population
    const std::size_t before = in.objective.used();
    double f = 0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // roundoff-limited or a forced stop: the run is over; restart below if budget remains
    }
    if (in.objective.used() == before) return;  // NLopt refused to start: never spin
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = restarts.uniform(lower[i], upper[i]);
  }
}

}  // namespace

std::vector<Contestant> nloptContestants() {
  const std::vector<std::pair<std::string, nlopt::algorithm>> algorithms = {
      {"bobyqa", nlopt::LN_BOBYQA}, {"sbplx", nlopt::LN_SBPLX}, {"neldermead", nlopt::LN_NELDERMEAD},
      {"crs2_lm", nlopt::GN_CRS2_LM}};
  std::vector<Contestant> out;
  for (const auto& [name, algorithm] : algorithms) {
    const nlopt::algorithm a = algorithm;
    out.push_back({"nlopt:" + name, "NLopt", "NLopt defaults", [a](const RunInput& in) { runNlopt(a, in); }});
  }
  return out;
}

}  // namespace skillforge::bench
