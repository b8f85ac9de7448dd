// Hill Climbing with acceleration (thesis §3.3.5.1): one variable at a time (in turn), try its
// step times -a, -1/a, 1/a and a (a = `acceleration`); move to the best of the four if it
// improves, and make that the variable's new step (a step that keeps working grows, a reversed
// one turns round); otherwise shrink the step by a. Steps start at each variable's change range
// (maxChange, or maxChangeDelta for durations) with `thesis = true`, by default at its typical
// change (the search space's scale). Done once every step is below `minStep` of its start.
// Beyond the thesis, by default the current solution is re-evaluated now and then (`reevaluate`)
// so one lucky evaluation of a noisy objective does not stop the climb.
#include <array>
#include <cmath>

#include "adaptive_neighbourhood.hpp"
#include "local_search.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::optimizers;

class HillClimbing final : public Optimizer {
 public:
  static SettingsSchema schema() {
    return thesisSchema() + ChangeRanges::schema() + Reevaluation::schema() + SettingsSchema{
        {"acceleration", Value(1.2), "how much a step grows after a good move and shrinks after a bad one", 1.0001, 100},
        {"minStep", Value(1e-6), "done when every step is below this fraction of its initial size", 0, 1},
    };
  }
  explicit HillClimbing(const OptimizerContext& c)
      : space_(c.space), ranges_(ChangeRanges::from(c.settings)), acceleration_(c.settings.real("acceleration")),
        min_step_(c.settings.real("minStep")), reevaluation_(Reevaluation::from(c.settings)) {
    requireParameters(space_, "hc");
    current_.x = initialPoint(space_);
    const bool thesis = c.settings.flag("thesis");
    for (const auto& p : space_) {
      step_.push_back(thesis ? ranges_.upper(p) : typicalChange(p));
      initial_step_.push_back(step_.back());
    }
  }

  std::vector<ParameterVector> ask() override {
    if (!started_ || reevaluation_.startIfDue()) return {current_.x};
    std::vector<ParameterVector> batch;
    for (const double factor : factors()) {
      ParameterVector y = current_.x;
      y[variable_] += step_[variable_] * factor;
      batch.push_back(clampToBounds(space_, y));
    }
    return batch;
  }

  void tell(const std::vector<ParameterVector>& candidates, const std::vector<double>& fitness) override {
    if (reevaluation_.pending) return reevaluation_.record(current_, fitness[0]);
    if (!started_) {
      current_.reset(candidates[0], fitness[0]);
      started_ = true;
      return;
    }
    const std::size_t b = bestIndex(fitness);
    if (fitness[b] > current_.fitness) {
      current_.reset(candidates[b], fitness[b]);
      step_[variable_] *= factors()[b];
    } else {
      step_[variable_] /= acceleration_;
    }
    variable_ = (variable_ + 1) % space_.size();
  }

  bool done() const override {
    for (std::size_t i = 0; i < step_.size(); ++i)
      if (std::abs(step_[i]) >= min_step_ * initial_step_[i]) return false;
    return true;
  }

  std::string status() const override { return "current=" + describe(current_.fitness); }

 private:
  std::array<double, 4> factors() const { return {-acceleration_, -1 / acceleration_, 1 / acceleration_, acceleration_}; }

  SearchSpace space_;
  ChangeRanges ranges_;
  double acceleration_, min_step_;
  std::vector<double> step_, initial_step_;
  Reevaluation reevaluation_;
  std::size_t variable_ = 0;
  Incumbent current_;
  bool started_ = false;
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(HillClimbing, "hc", "1.1.0",
                            "Hill Climbing with acceleration (thesis): per-variable steps that grow and shrink")
