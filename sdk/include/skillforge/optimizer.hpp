// An optimization algorithm, in ask/tell form: the kernel asks for a batch of candidates,
// evaluates them (in parallel where the executor can) and tells the algorithm their fitness.
// The one shape serves a hill climber (a batch of neighbours), a GA or CMA-ES (a generation).
// Fitness is maximized, as in the thesis.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "skillforge/parameters.hpp"
#include "skillforge/settings.hpp"
#include "skillforge/version.hpp"

namespace skillforge {

struct OptimizerContext {
  const Settings& settings;  // the plugin's settings, checked against its schema, defaults filled
  const SearchSpace& space;  // the parameters, their bounds and the starting point
  std::uint64_t seed;        // the only source of randomness: same seed, same run
};

class SKILLFORGE_EXPORT Optimizer {
 public:
  virtual ~Optimizer() = default;

  // The next candidates to evaluate, each inside the space's bounds. Never empty.
  virtual std::vector<ParameterVector> ask() = 0;

  // The fitness of the candidates of the last ask(), in their order (higher is better).
  // A failed experiment is told as -infinity.
  virtual void tell(const std::vector<ParameterVector>& candidates,
                    const std::vector<double>& fitness) = 0;

  // True once the algorithm has nothing left to try (converged, or its own iteration limit).
  virtual bool done() const { return false; }

  // One line of the algorithm's own state for the log, e.g. "temperature=12.5 step=0.4".
  virtual std::string status() const { return {}; }
};

}  // namespace skillforge
