// The pagmo2 algorithms the bridge offers, by the name a config gives in `pagmoAlgorithm`, each at
// pagmo's own default parameters except where ask/tell needs otherwise (see pagmo_algorithms.cpp).
#pragma once

#include <string>
#include <vector>

#include <pagmo/algorithm.hpp>

namespace skillforge::optimizers {

struct PagmoAlgorithmInfo {
  std::string name;
  std::string description;
  unsigned default_population;  // 0: 4 + 3 ln(n), CMA-ES's rule
  unsigned min_population;      // pagmo refuses a smaller population
};

const std::vector<PagmoAlgorithmInfo>& pagmoAlgorithms();
const PagmoAlgorithmInfo* findPagmoAlgorithm(const std::string& name);

// A pagmo algorithm that runs until its own stopping criteria (or forever, for those that have
// none): the bridge, not a generation count, decides when the run ends. `annealing_evaluations`
// sizes sa_corana's schedule (pagmo spends n_T_adj x bin_size x dimension evaluations on one
// annealing); 0 keeps pagmo's bin_size of 20.
pagmo::algorithm makePagmoAlgorithm(const std::string& name, unsigned seed, std::size_t dimension = 1,
                                    std::size_t annealing_evaluations = 0);

}  // namespace skillforge::optimizers
