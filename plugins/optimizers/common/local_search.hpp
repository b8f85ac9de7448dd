// What the single-solution optimizers (hcr, tabu, sa, hc) share: the current solution, the best
// one seen, and the first evaluation, which is always the starting point (the hand-made
// behaviour), so a run's log starts with its baseline.
#pragma once

#include <cmath>
#include <limits>
#include <sstream>

#include <skillforge/skillforge.hpp>

namespace skillforge::optimizers {

struct Scored {
  ParameterVector x;
  double fitness = -std::numeric_limits<double>::infinity();
};

// Index of the highest fitness (the first of equals); -inf counts as worst.
inline std::size_t bestIndex(const std::vector<double>& fitness) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < fitness.size(); ++i)
    if (fitness[i] > fitness[best]) best = i;
  return best;
}

inline std::string describe(double fitness) {
  std::ostringstream out;
  out << fitness;
  return out.str();
}

// Every digit, so a status line can be read back exactly.
inline std::string precise(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace skillforge::optimizers
