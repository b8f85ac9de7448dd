// The neighbourhood hcr, tabu and sa draw from, in one of two kinds.
//
// `thesis = true` (what a config written with the thesis's keys asks for, kernel's
// readThesisKeys): the thesis's (§3.3.4), every variable changed by a uniform amount in its change
// range, fixed unless `stepAdaptation`. In 20-60 dimensions that move is a random jump: it
// changes every variable at once by up to the whole range, and loses to uniform random search.
//
// By default: `coordinates` variables on average (at least one) change, each by a Gaussian step
// of its typical change (the search space's scale) times a factor the 1/5th success rule adapts
// (Rechenberg): a local search that closes in on an optimum, in any dimension.
#pragma once

#include <algorithm>
#include <vector>

#include <skillforge/skillforge.hpp>

#include "neighbourhood.hpp"

namespace skillforge::optimizers {

// The `thesis` setting every optimizer that has a thesis form shares.
inline SettingsSchema thesisSchema() {
  return {{"thesis", Value(false),
           "true: the thesis's algorithm (its change ranges, fixed steps, fitness-unit settings); "
           "false: scaled, adaptive steps (a config with the thesis's minChange/maxChange keys gets true)"}};
}

class Neighbourhood {
 public:
  static SettingsSchema schema() {
    return thesisSchema() + ChangeRanges::schema() + StepAdaptation::schema() + SettingsSchema{
        {"coordinates", Value(2.0), "without thesis: how many variables a neighbour changes on average (at least one)",
         1, 1e6},
    };
  }
  Neighbourhood(const Settings& s, const SearchSpace& space)
      : thesis_(s.flag("thesis")), ranges_(ChangeRanges::from(s)), adaptation_(StepAdaptation::from(s)),
        coordinates_(s.real("coordinates")), scale_(stepScales(space, thesis_, ranges_)) {
    if (!thesis_) adaptation_.enabled = true;  // the adaptive neighbourhood always adapts
  }

  bool thesis() const { return thesis_; }
  bool adapting() const { return adaptation_.enabled; }
  double factor() const { return adaptation_.factor; }
  void record(bool improved) { adaptation_.record(improved); }

  // Parameter i's step now: the unit a distance between solutions is measured in.
  double step(std::size_t i) const {
    return scale_[i] * adaptation_.factor;
  }

  ParameterVector draw(const SearchSpace& space, const ParameterVector& x, Random& random) const {
    if (thesis_) return neighbour(space, x, ranges_, random, adaptation_.factor);
    ParameterVector y = x;
    const double p = std::min(1.0, coordinates_ / static_cast<double>(x.size()));
    bool changed = false;
    for (std::size_t i = 0; i < y.size(); ++i)
      if (random.chance(p)) {
        y[i] += random.normal(0, scale_[i] * adaptation_.factor);
        changed = true;
      }
    if (!changed) {
      const auto i = static_cast<std::size_t>(random.below(y.size()));
      y[i] += random.normal(0, scale_[i] * adaptation_.factor);
    }
    return clampToBounds(space, y);
  }

 private:
  bool thesis_;
  ChangeRanges ranges_;
  StepAdaptation adaptation_;
  double coordinates_;
  std::vector<double> scale_;
};

}  // namespace skillforge::optimizers
