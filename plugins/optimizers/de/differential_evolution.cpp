// Differential Evolution, jDE (Brest et al., "Self-Adapting Control Parameters in Differential
// Evolution", IEEE TEVC 2006) with JADE's current-to-pbest/1 mutation (Zhang & Sanderson 2009):
// beyond the thesis.
//
// Each member carries its own F and CR; a trial regenerates them (F in [0.1, 1], CR in [0, 1])
// with probability 0.1 and keeps them when it replaces its parent, so the settings that work
// spread with the members that have them. A trial of member i is
//   v = x_i + F (x_pbest - x_i) + F (x_r1 - x_r2),
// x_pbest one of the best `pBest` fraction, crossed with x_i gene by gene with probability CR
// (one gene from v always). A coordinate outside the bounds is put halfway between the parent
// and the bound it crossed.
//
// The first population is the start and popSize - 1 points spread around it by a Gaussian of
// sigma0 times each parameter's typical change (the search space's scale; with `thesis = true`,
// half its change range, as cmaes measures), not the whole box: the box of a behaviour's
// parameters is far wider than the region where it still works (a kick whose parameters are
// drawn from their joint ranges falls). `sigma0` is named as CMA-ES's, which means the same, so
// a cmaes config runs DE with `algorithm` changed.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "adaptive_neighbourhood.hpp"
#include "local_search.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::optimizers;

class DifferentialEvolution final : public Optimizer {
 public:
  static SettingsSchema schema() {
    return thesisSchema() + ChangeRanges::schema() + SettingsSchema{
        {"popSize", Value(20), "members of the population (4 or more)", 4, 100000},
        {"sigma0", Value(1.0), "the first population's spread around the start, in units of each parameter's scale", 1e-9,
         1e9},
        {"pBest", Value(0.2), "the fraction of best members a trial is drawn towards", 1e-9, 1},
        {"F", Value(0.5), "every member's first mutation factor (jDE adapts it in [0.1, 1])", 0, 2},
        {"CR", Value(0.9), "every member's first crossover rate (jDE adapts it in [0, 1])", 0, 1},
    };
  }
  explicit DifferentialEvolution(const OptimizerContext& c)
      : space_(c.space), pop_size_(static_cast<std::size_t>(c.settings.integer("popSize"))),
        spread_(c.settings.real("sigma0")), p_best_(c.settings.real("pBest")), random_(c.seed) {
    requireParameters(space_, "de");
    scale_ = stepScales(space_, c.settings.flag("thesis"), ChangeRanges::from(c.settings));
    members_.resize(pop_size_);
    for (auto& m : members_) {
      m.f = c.settings.real("F");
      m.cr = c.settings.real("CR");
    }
  }

  std::vector<ParameterVector> ask() override {
    std::vector<ParameterVector> batch;
    trials_.clear();
    if (!started_) {
      const ParameterVector start = initialPoint(space_);
      batch.push_back(start);
      while (batch.size() < pop_size_) {
        ParameterVector y = start;
        for (std::size_t i = 0; i < y.size(); ++i) y[i] += random_.normal(0, spread_ * scale_[i]);
        batch.push_back(clampToBounds(space_, y));
      }
      return batch;
    }
    std::vector<std::size_t> order(pop_size_);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return members_[a].fitness > members_[b].fitness; });
    const std::size_t n_best = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(p_best_ * pop_size_)));
    for (std::size_t i = 0; i < pop_size_; ++i) {
      const Member& target = members_[i];
      Trial t;
      t.f = random_.chance(kRegenerate) ? 0.1 + 0.9 * random_.uniform() : target.f;
      t.cr = random_.chance(kRegenerate) ? random_.uniform() : target.cr;
      const Member& best = members_[order[random_.below(n_best)]];
      const std::size_t r1 = other(i, i), r2 = other(i, r1);
      ParameterVector y = target.x;
      const std::size_t always = random_.below(y.size());
      for (std::size_t j = 0; j < y.size(); ++j) {
        if (j != always && !random_.chance(t.cr)) continue;
        double v = target.x[j] + t.f * (best.x[j] - target.x[j]) + t.f * (members_[r1].x[j] - members_[r2].x[j]);
        if (v < space_[j].lower) v = 0.5 * (space_[j].lower + target.x[j]);
        if (v > space_[j].upper) v = 0.5 * (space_[j].upper + target.x[j]);
        y[j] = v;
      }
      batch.push_back(y);
      trials_.push_back(t);
    }
    return batch;
  }

  void tell(const std::vector<ParameterVector>& candidates, const std::vector<double>& fitness) override {
    if (!started_) {
      for (std::size_t i = 0; i < pop_size_; ++i) {
        members_[i].x = candidates[i];
        members_[i].fitness = fitness[i];
      }
      started_ = true;
      return;
    }
    for (std::size_t i = 0; i < pop_size_; ++i)
      if (fitness[i] >= members_[i].fitness) {
        members_[i] = {candidates[i], fitness[i], trials_[i].f, trials_[i].cr};
        ++replaced_;
      }
    ++generation_;
  }

  std::string status() const override {
    double best = -std::numeric_limits<double>::infinity();
    for (const auto& m : members_) best = std::max(best, m.fitness);
    return "generation=" + std::to_string(generation_) + " best=" + precise(best) +
           " replaced=" + std::to_string(replaced_);
  }

 private:
  static constexpr double kRegenerate = 0.1;  // jDE's tau1 = tau2

  struct Member {
    ParameterVector x;
    double fitness = -std::numeric_limits<double>::infinity();
    double f = 0.5, cr = 0.9;
  };
  struct Trial {
    double f, cr;
  };

  // A member other than `a` and `b`, uniformly (popSize >= 4 leaves two to choose from).
  std::size_t other(std::size_t a, std::size_t b) {
    for (;;) {
      const std::size_t k = random_.below(pop_size_);
      if (k != a && k != b) return k;
    }
  }

  SearchSpace space_;
  std::size_t pop_size_;
  double spread_, p_best_;
  std::vector<double> scale_;  // each parameter's unit of spread
  Random random_;
  std::vector<Member> members_;
  std::vector<Trial> trials_;  // the F and CR of each trial of the last ask()
  bool started_ = false;
  std::size_t generation_ = 0, replaced_ = 0;
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(DifferentialEvolution, "de", "1.0.0",
                            "Differential Evolution (jDE, current-to-pbest/1), spread around the start by the scale")
