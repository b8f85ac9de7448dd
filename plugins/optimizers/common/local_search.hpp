// What the single-solution optimizers (hcr, tabu, sa, hc) share: the current solution, the best
// one seen, and the first evaluation, which is always the starting point (the hand-made
// behaviour), so a run's log starts with its baseline.
#pragma once

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include <skillforge/skillforge.hpp>

#include "adaptive_neighbourhood.hpp"

namespace skillforge::optimizers {

struct Scored {
  ParameterVector x;
  double fitness = -std::numeric_limits<double>::infinity();
};

// Optional, beyond the thesis: under noise, an elitist search that keeps the first lucky value of
// its current solution can never move again (nothing real beats the luck). Every `reevaluate`
// iterations the current solution is evaluated once more and its fitness becomes the mean of all
// its evaluations, so a lucky value is worn down. A re-evaluation that repeats the value exactly
// shows the objective is deterministic, and re-evaluating stops.
struct Reevaluation {
  int every = 0;  // 0: never (the thesis)
  int since = 0;  // iterations since the last re-evaluation
  bool pending = false;

  static SettingsSchema schema() {
    return {{"reevaluate", Value(-1),
             "every this many iterations, evaluate the current solution again and keep the mean "
             "(0: never; -1: 3, or never with thesis = true)",
             -1, 1000000}};
  }
  static Reevaluation from(const Settings& s) {
    const auto every = static_cast<int>(s.integer("reevaluate"));
    return {every >= 0 ? every : (s.flag("thesis") ? 0 : kDefaultEvery)};
  }
  static constexpr int kDefaultEvery = 3;  // a quarter of a (1+1) search's evaluations, where it is noisy

  // In tell(), for the re-evaluation asked for: folds it into the incumbent's mean.
  template <class Incumbent>
  void record(Incumbent& current, double f) {
    pending = false;
    if (f == current.fitness && current.evaluations == 1) {
      every = 0;  // the same value again: no noise to average out
      return;
    }
    current.addEvaluation(f);
  }

  // Makes the next ask() a re-evaluation (where re-evaluating is on).
  void dueNow() { since = every; }

  // In ask(): true when this batch is the re-evaluation of the current solution.
  bool startIfDue() {
    if (every == 0 || ++since <= every) return false;
    since = 0;
    pending = true;
    return true;
  }
};

// The current solution with every evaluation of it, for Reevaluation.
struct Incumbent : Scored {
  double sum = 0;
  int evaluations = 0;

  void reset(ParameterVector at, double f) {
    x = std::move(at);
    fitness = sum = f;
    evaluations = 1;
  }
  void addEvaluation(double f) {
    sum += f;
    ++evaluations;
    fitness = sum / evaluations;
  }
};

// Index of the highest fitness (the first of equals); -inf counts as worst.
inline std::size_t bestIndex(const std::vector<double>& fitness) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < fitness.size(); ++i)
    if (fitness[i] > fitness[best]) best = i;
  return best;
}

// Hill climbing's move, hcr's and tabu's: to the best of the batch if it beats the current
// solution (the first batch, the start, always); the step adaptation learns whether it did.
inline void climb(Incumbent& current, bool& started, Neighbourhood& adaptation,
                  const std::vector<ParameterVector>& candidates, const std::vector<double>& fitness) {
  const std::size_t b = bestIndex(fitness);
  const bool improved = fitness[b] > current.fitness;
  if (!started || improved) current.reset(candidates[b], fitness[b]);
  if (started) adaptation.record(improved);
  started = true;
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
