// Simulated Annealing (thesis §3.3.5.3): a random neighbour replaces the current solution if it
// is better, or, if worse by D, with probability exp(D / T). T starts at `temperature` and is
// multiplied by `cool` after every evaluation. After `saRestart` iterations without a new best
// the search restarts from the best. With `thesis = true`, T is in fitness units (`temperature`)
// and the neighbourhood is the thesis's. By default T is `relativeTemperature` times the observed
// spread of fitness, the running mean of |D| over the worse neighbours seen, so the same setting
// suits any objective's scale, and the neighbourhood is the adaptive one (adaptive_neighbourhood.hpp),
// whose shrinking steps shrink the spread and with it T.
//
// Under noise (by default, not with `thesis = true`): a one-solution search whose steps gain less
// than the noise can hide cannot tell better from luckier; it takes noise for progress, wanders
// uphill (in many dimensions most moves are worse) and returns to its luckiest value, which is
// a worse point as often as not (bench/optimizers' noisy Rosenbrock 60D: sa ended above its
// start). So SA measures the noise and acts on what it can tell apart:
// - the noise's sd: from repeated evaluations of the current solution (Reevaluation), counting
//   only values nobody chose (the start's first value and the re-evaluations; an accepted
//   neighbour's first value was chosen for looking good, and would inflate it);
// - a move counts as better only when it looks better by more than `noiseMargin` sd's of the
//   comparison's noise (one new value against the mean of the current's k: sd sqrt(1 + 1/k));
//   a worse move is accepted with probability exp((D - margin) / T), as before in T's units;
// - the best solution, where restarts return, is the best *estimate* (the mean of two or more
//   evaluations), not the luckiest single value.
// The 1/5th rule still counts an apparent improvement as a success: with the margin it would
// count almost none where the noise hides every gain, shrink the step to nothing and freeze.
// A deterministic objective is seen to be one by its first re-evaluation (the same value): the
// noise is then 0 and the run is exactly what it was without any of this.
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
        {"noiseMargin", Value(0.5),
         "without thesis, under noise: a move counts as better only beyond this many sd's of the measured noise",
         0, 1e9},
    };
  }
  explicit SimulatedAnnealing(const OptimizerContext& c)
      : space_(c.space), neighbourhood_(c.settings, c.space), reevaluation_(Reevaluation::from(c.settings)),
        temperature_(c.settings.real(neighbourhood_.thesis() ? "temperature" : "relativeTemperature")),
        cool_(c.settings.real("cool")), restart_after_(static_cast<int>(c.settings.integer("saRestart"))),
        margin_(c.settings.real("noiseMargin")), random_(c.seed) {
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
      if (!neighbourhood_.thesis()) measureNoise(f);
      reevaluation_.record(current_, f);
      if (current_.x == best_.x) best_ = current_;  // restarts must not return to a lucky value, nor forget its evaluations
      else if (noisy() && current_.fitness > best_.fitness) {  // a better estimate: the new best
        best_ = current_;
        since_best_ = 0;
      }
      return;
    }
    if (!started_) {
      current_.reset(candidates[0], f);
      best_ = current_;
      started_ = true;
      unchosen_ = {f, 1};  // nothing chose the start
      return;
    }
    const double apparent = f - current_.fitness;
    const double noise = noisy() ? std::sqrt(noise_variance_ * (1 + 1.0 / current_.evaluations)) : 0.0;
    const double change = apparent - margin_ * noise;  // the apparent change, unless the noise could explain it
    if (!neighbourhood_.thesis() && apparent < 0 && std::isfinite(apparent))
      spread_ = spread_ > 0 ? (1 - kSpreadWeight) * spread_ + kSpreadWeight * -apparent : -apparent;
    const double t = neighbourhood_.thesis() ? temperature_ : temperature_ * spread_;
    const bool accept = change > 0 || std::isinf(current_.fitness) ||
                        (std::isfinite(change) && t > 0 && random_.uniform() < std::exp(change / t));
    neighbourhood_.record(apparent > 0);
    if (accept) {
      current_.reset(candidates[0], f);
      unchosen_ = {};  // its value was chosen
    }
    if (f > best_.fitness && !noisy()) {  // under noise a single value is as likely luck: see above
      best_.reset(candidates[0], f);
      since_best_ = 0;
    } else if (++since_best_ >= restart_after_) {
      current_ = best_;
      unchosen_ = {};
      reevaluation_.dueNow();  // the best may be a lucky value: measure it again on every return
      since_best_ = 0;
      ++restarts_;
    }
    temperature_ *= cool_;
  }

  std::string status() const override {
    const double t = neighbourhood_.thesis() ? temperature_ : temperature_ * spread_;
    return "current=" + precise(current_.fitness) + " T=" + describe(t) + " restarts=" + std::to_string(restarts_) +
           (neighbourhood_.adapting() ? " step=" + describe(neighbourhood_.factor()) : "") +
           (noisy() ? " noise=" + describe(std::sqrt(noise_variance_)) : "");
  }

 private:
  bool noisy() const { return noise_variance_ > 0; }

  // A re-evaluation `f` of the current solution: against the mean of its earlier unchosen values
  // (k of them), f - mean has variance sigma^2 (1 + 1/k); the estimate is the mean over all.
  void measureNoise(double f) {
    if (!std::isfinite(f)) return;
    if (unchosen_.count > 0) {
      const double k = unchosen_.count, d = f - unchosen_.sum / k;
      noise_variance_ += (d * d * k / (k + 1) - noise_variance_) / ++noise_samples_;
    }
    unchosen_.sum += f;
    ++unchosen_.count;
  }

  SearchSpace space_;
  static constexpr double kSpreadWeight = 0.1;  // the spread follows the last ten or so worse neighbours

  Neighbourhood neighbourhood_;
  Reevaluation reevaluation_;
  double temperature_, cool_;  // without thesis: in units of spread_
  double spread_ = 0;          // running mean of |D| over worse neighbours (0: none seen yet)
  int restart_after_;
  double margin_;              // noiseMargin
  double noise_variance_ = 0;  // of one evaluation (0: none seen, or not measured with thesis = true)
  int noise_samples_ = 0;
  struct {
    double sum = 0;
    int count = 0;
  } unchosen_;  // the current solution's values that no acceptance chose
  Random random_;
  Incumbent current_;
  Incumbent best_;
  bool started_ = false;
  int since_best_ = 0, restarts_ = 0;
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(SimulatedAnnealing, "sa", "1.2.0",
                            "Simulated Annealing (thesis): accept worse moves with probability exp(D/T), restart from the best")
