// Simulated Annealing (thesis §3.3.5.3): a random neighbour replaces the current solution if it
// is better, or, if worse by D, with probability exp(D / T). T starts at `temperature` and is
// multiplied by `cool` after every evaluation. After `saRestart` iterations without a new best
// the search restarts from the best. With `thesis = true`, T is in fitness units (`temperature`)
// and the neighbourhood is the thesis's. By default T is `relativeTemperature` times the observed
// spread of fitness, the running mean of |D| over the worse neighbours seen, so the same setting
// suits any objective's scale, and the neighbourhood is the adaptive one (adaptive_neighbourhood.hpp),
// whose shrinking steps shrink the spread and with it T.
#include <cmath>

#include "adaptive_neighbourhood.hpp"
#include "local_search.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::optimizers;

class SimulatedAnnealing final : public Optimizer {
 public:
  static SettingsSchema schema() {
    return Neighbourhood::schema() + Reevaluation::schema() + SettingsSchema{
        {"temperature", Value(1.0), "with thesis = true: initial temperature, in fitness units", 1e-300, 1e300},
        {"relativeTemperature", Value(1.0),
         "without thesis: initial temperature in units of the observed fitness spread (mean |D| of worse neighbours)",
         1e-300, 1e300},
        {"cool", Value(0.99), "temperature factor after each evaluation", 1e-9, 1},
        {"saRestart", Value(100), "iterations without a new best before restarting from the best", 1, 100000000},
    };
  }
  explicit SimulatedAnnealing(const OptimizerContext& c)
      : space_(c.space), neighbourhood_(c.settings, c.space), reevaluation_(Reevaluation::from(c.settings)),
        temperature_(c.settings.real(neighbourhood_.thesis() ? "temperature" : "relativeTemperature")),
        cool_(c.settings.real("cool")), restart_after_(static_cast<int>(c.settings.integer("saRestart"))),
        random_(c.seed) {
    requireParameters(space_, "sa");
    current_.x = initialPoint(space_);
  }

  std::vector<ParameterVector> ask() override {
    if (!started_ || reevaluation_.startIfDue()) return {current_.x};
    return {neighbourhood_.draw(space_, current_.x, random_)};
  }

  void tell(const std::vector<ParameterVector>& candidates, const std::vector<double>& fitness) override {
    const double f = fitness[0];
    if (reevaluation_.pending) {
      reevaluation_.record(current_, f);
      if (current_.x == best_.x) best_ = current_;  // restarts must not return to a lucky value, nor forget its evaluations
      return;
    }
    if (!started_) {
      current_.reset(candidates[0], f);
      best_ = current_;
      started_ = true;
      return;
    }
    const double change = f - current_.fitness;
    if (!neighbourhood_.thesis() && change < 0 && std::isfinite(change))
      spread_ = spread_ > 0 ? (1 - kSpreadWeight) * spread_ + kSpreadWeight * -change : -change;
    const double t = neighbourhood_.thesis() ? temperature_ : temperature_ * spread_;
    const bool accept = change > 0 || std::isinf(current_.fitness) ||
                        (std::isfinite(change) && t > 0 && random_.uniform() < std::exp(change / t));
    neighbourhood_.record(change > 0);
    if (accept) current_.reset(candidates[0], f);
    if (f > best_.fitness) {
      best_.reset(candidates[0], f);
      since_best_ = 0;
    } else if (++since_best_ >= restart_after_) {
      current_ = best_;
      reevaluation_.dueNow();  // the best may be a lucky value: measure it again on every return
      since_best_ = 0;
      ++restarts_;
    }
    temperature_ *= cool_;
  }

  std::string status() const override {
    const double t = neighbourhood_.thesis() ? temperature_ : temperature_ * spread_;
    return "current=" + precise(current_.fitness) + " T=" + describe(t) + " restarts=" + std::to_string(restarts_) +
           (neighbourhood_.adapting() ? " step=" + describe(neighbourhood_.factor()) : "");
  }

 private:
  SearchSpace space_;
  static constexpr double kSpreadWeight = 0.1;  // the spread follows the last ten or so worse neighbours

  Neighbourhood neighbourhood_;
  Reevaluation reevaluation_;
  double temperature_, cool_;  // without thesis: in units of spread_
  double spread_ = 0;          // running mean of |D| over worse neighbours (0: none seen yet)
  int restart_after_;
  Random random_;
  Incumbent current_;
  Incumbent best_;
  bool started_ = false;
  int since_best_ = 0, restarts_ = 0;
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(SimulatedAnnealing, "sa", "1.1.0",
                            "Simulated Annealing (thesis): accept worse moves with probability exp(D/T), restart from the best")
