#include "pagmo_algorithms.hpp"

#include <algorithm>
#include <stdexcept>

#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/compass_search.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/algorithms/xnes.hpp>

namespace skillforge::optimizers {
namespace {
// Generations per evolve() call: effectively unbounded. The bridge stops a run by cancelling the
// evaluation pagmo is waiting for, so the algorithm's own schedule is never cut into pieces.
constexpr unsigned kEndless = 1u << 30;
}  // namespace

const std::vector<PagmoAlgorithmInfo>& pagmoAlgorithms() {
  static const std::vector<PagmoAlgorithmInfo> all = {
      {"cmaes", "CMA-ES (Hansen), restarted when it converges", 0, 5},
      {"xnes", "exponential natural evolution strategies", 0, 4},
      {"de", "differential evolution (rand/1/exp)", 20, 5},
      {"sade", "self-adaptive differential evolution (jDE)", 20, 7},
      {"de1220", "pagmo's self-adaptive DE over 18 variants", 20, 7},
      {"pso", "particle swarm optimization (canonical, constriction factor)", 20, 2},
      {"sga", "simple genetic algorithm (exponential crossover, polynomial mutation, tournament)", 20, 2},
      {"sa_corana", "simulated annealing with Corana's adaptive step ranges", 1, 1},
      {"gwo", "grey wolf optimizer", 20, 3},
      {"bee_colony", "artificial bee colony", 20, 2},
      {"ihs", "improved harmony search", 20, 1},
      {"compass_search", "compass (pattern) search, restarted when its step is spent", 1, 1},
  };
  return all;
}

const PagmoAlgorithmInfo* findPagmoAlgorithm(const std::string& name) {
  for (const auto& a : pagmoAlgorithms())
    if (a.name == name) return &a;
  return nullptr;
}

pagmo::algorithm makePagmoAlgorithm(const std::string& name, unsigned seed, std::size_t dimension,
                                    std::size_t annealing_evaluations) {
  // force_bounds: CMA-ES and xNES would otherwise sample outside the bounds, which the kernel refuses.
  if (name == "cmaes") return pagmo::algorithm(pagmo::cmaes(kEndless, -1, -1, -1, -1, 0.5, 1e-6, 1e-6, false, true, seed));
  if (name == "xnes") return pagmo::algorithm(pagmo::xnes(kEndless, -1, -1, -1, -1, 1e-6, 1e-6, false, true, seed));
  if (name == "de") return pagmo::algorithm(pagmo::de(kEndless, 0.8, 0.9, 2u, 1e-6, 1e-6, seed));
  if (name == "sade") return pagmo::algorithm(pagmo::sade(kEndless, 2u, 1u, 1e-6, 1e-6, false, seed));
  if (name == "de1220")
    return pagmo::algorithm(pagmo::de1220(kEndless, pagmo::de1220_statics<void>::allowed_variants, 1u, 1e-6, 1e-6, false, seed));
  if (name == "pso") return pagmo::algorithm(pagmo::pso(kEndless, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed));
  if (name == "sga") return pagmo::algorithm(pagmo::sga(kEndless, .90, 1., 0.02, 1., 2u, "exponential", "polynomial", "tournament", seed));
  if (name == "sa_corana") {
    constexpr unsigned kTemperatureSteps = 10;  // pagmo's n_T_adj
    const std::size_t per_bin = kTemperatureSteps * std::max<std::size_t>(dimension, 1);
    const unsigned bin_size =
        annealing_evaluations == 0 ? 20u : static_cast<unsigned>(std::max<std::size_t>(1, annealing_evaluations / per_bin));
    return pagmo::algorithm(pagmo::simulated_annealing(10., .1, kTemperatureSteps, 1u, bin_size, 1., seed));
  }
  if (name == "gwo") return pagmo::algorithm(pagmo::gwo(kEndless, seed));
  if (name == "bee_colony") return pagmo::algorithm(pagmo::bee_colony(kEndless, 20u, seed));
  if (name == "ihs") return pagmo::algorithm(pagmo::ihs(kEndless, 0.85, 0.35, 0.99, 1e-5, 1., seed));
  if (name == "compass_search") return pagmo::algorithm(pagmo::compass_search(kEndless, .1, .01, .5));
  throw std::invalid_argument("unknown pagmo algorithm '" + name + "'");
}

}  // namespace skillforge::optimizers
