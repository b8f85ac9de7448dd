// Genetic Algorithm (thesis §3.3.5.4): elitism, rank-based roulette-wheel selection, uniform
// crossover and per-gene mutation. The first population is the starting point and popSize - 1
// of its neighbours; each generation keeps the nElite best and breeds the rest: two parents
// picked with probability proportional to their rank (the best has rank popSize), each gene from
// the second parent with probability pCrossover, each gene changed with probability pMutate by
// a random amount in its change range (with `thesis = true`, the thesis's GA).
//
// By default the mutation adapts (self-adaptation, as in evolution strategies): each individual
// carries a step factor; a child's is its first parent's times e^(N(0, 1) / sqrt(2 n)), and a
// mutated gene moves by a Gaussian of that factor times the gene's typical change (the search
// space's scale). Selection keeps the individuals whose steps worked, and with them their steps.
// The first population spreads around the start by the same Gaussian.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "adaptive_neighbourhood.hpp"
#include "local_search.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::optimizers;

class GeneticAlgorithm final : public Optimizer {
 public:
  static SettingsSchema schema() {
    return thesisSchema() + ChangeRanges::schema() + SettingsSchema{
        {"popSize", Value(20), "individuals per generation", 2, 100000},
        {"nElite", Value(2), "best individuals kept unchanged each generation (< popSize)", 0, 100000},
        {"pMutate", Value(0.1), "probability that a gene mutates", 0, 1},
        {"pCrossover", Value(0.5), "probability that a gene comes from the second parent", 0, 1},
    };
  }
  explicit GeneticAlgorithm(const OptimizerContext& c)
      : space_(c.space), ranges_(ChangeRanges::from(c.settings)),
        pop_size_(static_cast<std::size_t>(c.settings.integer("popSize"))),
        n_elite_(static_cast<std::size_t>(c.settings.integer("nElite"))), p_mutate_(c.settings.real("pMutate")),
        p_crossover_(c.settings.real("pCrossover")), thesis_(c.settings.flag("thesis")), random_(c.seed) {
    requireParameters(space_, "ga");
    for (const auto& p : space_) scale_.push_back(typicalChange(p));
    tau_ = 1 / std::sqrt(2.0 * static_cast<double>(space_.size()));
    if (n_elite_ >= pop_size_) {
      const Value& where = c.settings.at("nElite");
      throw InputError(where.where.describe() + ": 'nElite' = " + std::to_string(n_elite_) +
                       " must be smaller than 'popSize' = " + std::to_string(pop_size_));
    }
  }

  std::vector<ParameterVector> ask() override {
    std::vector<ParameterVector> batch;
    asked_factors_.clear();
    if (population_.empty()) {
      batch.push_back(initialPoint(space_));
      asked_factors_.push_back(1.0);
      while (batch.size() < pop_size_) {
        if (thesis_) {
          batch.push_back(neighbour(space_, batch[0], ranges_, random_));
        } else {
          ParameterVector y = batch[0];
          for (std::size_t i = 0; i < y.size(); ++i) y[i] += random_.normal(0, scale_[i]);
          batch.push_back(clampToBounds(space_, y));
        }
        asked_factors_.push_back(1.0);
      }
      return batch;
    }
    // Ranked best first; weights popSize, popSize - 1, ..., 1.
    const std::size_t n = population_.size();
    const double total = static_cast<double>(n * (n + 1) / 2);
    auto pick = [&]() -> const Member& {
      double r = random_.uniform() * total;
      for (std::size_t k = 0; k < n; ++k) {
        r -= static_cast<double>(n - k);
        if (r < 0) return population_[k];
      }
      return population_.back();
    };
    while (batch.size() < pop_size_ - n_elite_) {
      const Member& first = pick();
      const Member& second = pick();
      ParameterVector child = first.x;
      const double factor = thesis_ ? 1.0 : first.factor * std::exp(tau_ * random_.normal());
      for (std::size_t i = 0; i < child.size(); ++i) {
        if (random_.chance(p_crossover_)) child[i] = second.x[i];
        if (!random_.chance(p_mutate_)) continue;
        child[i] += thesis_ ? random_.uniform(ranges_.lower(space_[i]), ranges_.upper(space_[i]))
                            : random_.normal(0, factor * scale_[i]);
      }
      batch.push_back(clampToBounds(space_, child));
      asked_factors_.push_back(factor);
    }
    return batch;
  }

  void tell(const std::vector<ParameterVector>& candidates, const std::vector<double>& fitness) override {
    std::vector<Member> next;
    for (std::size_t k = 0; k < n_elite_ && k < population_.size(); ++k) next.push_back(population_[k]);
    for (std::size_t i = 0; i < candidates.size(); ++i)
      next.push_back({candidates[i], fitness[i], i < asked_factors_.size() ? asked_factors_[i] : 1.0});
    std::stable_sort(next.begin(), next.end(), [](const Member& a, const Member& b) { return a.fitness > b.fitness; });
    population_ = std::move(next);
    ++generation_;
  }

  std::string status() const override {
    return "generation=" + std::to_string(generation_) +
           (population_.empty() ? "" : " best=" + precise(population_.front().fitness)) +
           (thesis_ || population_.empty() ? "" : " step=" + describe(population_.front().factor));
  }

 private:
  struct Member {
    ParameterVector x;
    double fitness;
    double factor;  // its mutation step, times each gene's typical change
  };

  SearchSpace space_;
  ChangeRanges ranges_;
  std::size_t pop_size_, n_elite_;
  double p_mutate_, p_crossover_;
  bool thesis_;
  std::vector<double> scale_;
  double tau_;
  Random random_;
  std::vector<Member> population_;  // best first
  std::vector<double> asked_factors_;  // the step factor of each candidate of the last ask()
  std::size_t generation_ = 0;
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(GeneticAlgorithm, "ga", "1.1.0",
                            "Genetic Algorithm (thesis): elitism, rank roulette, uniform crossover, mutation")
