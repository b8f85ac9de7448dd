// Simulated Annealing (thesis §3.3.5.3): a random neighbour replaces the current solution if it
// is better, or, if worse by D, with probability exp(D / T). T starts at `temperature` and is
// multiplied by `cool` after every evaluation. After `saRestart` iterations without a new best
// the search restarts from the best. T is in fitness units: scale it to the objective.
#include <cmath>

#include "local_search.hpp"
#include "neighbourhood.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::optimizers;

class SimulatedAnnealing final : public Optimizer {
 public:
  static SettingsSchema schema() {
    return ChangeRanges::schema() + StepAdaptation::schema() + Reevaluation::schema() + SettingsSchema{
        {"temperature", Value(1.0), "initial temperature, in fitness units", 1e-300, 1e300},
        {"cool", Value(0.99), "temperature factor after each evaluation", 1e-9, 1},
        {"saRestart", Value(100), "iterations without a new best before restarting from the best", 1, 100000000},
    };
  }
  explicit SimulatedAnnealing(const OptimizerContext& c)
      : space_(c.space), ranges_(ChangeRanges::from(c.settings)), adaptation_(StepAdaptation::from(c.settings)),
        reevaluation_(Reevaluation::from(c.settings)), temperature_(c.settings.real("temperature")),
        cool_(c.settings.real("cool")), restart_after_(static_cast<int>(c.settings.integer("saRestart"))),
        random_(c.seed) {
    requireParameters(space_, "sa");
    current_.x = initialPoint(space_);
  }

  std::vector<ParameterVector> ask() override {
    if (!started_ || reevaluation_.startIfDue()) return {current_.x};
    return {neighbour(space_, current_.x, ranges_, random_, adaptation_.factor)};
  }

  void tell(const std::vector<ParameterVector>& candidates, const std::vector<double>& fitness) override {
    const double f = fitness[0];
    if (reevaluation_.pending) {
      reevaluation_.record(current_, f);
      if (current_.x == best_.x) best_.fitness = current_.fitness;  // restarts must not return to a lucky value
      return;
    }
    if (!started_) {
      current_.reset(candidates[0], f);
      best_ = {candidates[0], f};
      started_ = true;
      return;
    }
    const double change = f - current_.fitness;
    const bool accept = change > 0 || std::isinf(current_.fitness) ||
                        (std::isfinite(change) && random_.uniform() < std::exp(change / temperature_));
    adaptation_.record(change > 0);
    if (accept) current_.reset(candidates[0], f);
    if (f > best_.fitness) {
      best_ = {candidates[0], f};
      since_best_ = 0;
    } else if (++since_best_ >= restart_after_) {
      current_.reset(best_.x, best_.fitness);
      since_best_ = 0;
      ++restarts_;
    }
    temperature_ *= cool_;
  }

  std::string status() const override {
    return "current=" + precise(current_.fitness) + " T=" + describe(temperature_) +
           " restarts=" + std::to_string(restarts_) + (adaptation_.enabled ? " step=" + describe(adaptation_.factor) : "");
  }

 private:
  SearchSpace space_;
  ChangeRanges ranges_;
  StepAdaptation adaptation_;
  Reevaluation reevaluation_;
  double temperature_, cool_;
  int restart_after_;
  Random random_;
  Incumbent current_;
  Scored best_;
  bool started_ = false;
  int since_best_ = 0, restarts_ = 0;
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(SimulatedAnnealing, "sa", "1.0.0",
                            "Simulated Annealing (thesis): accept worse moves with probability exp(D/T), restart from the best")
