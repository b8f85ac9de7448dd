// Genetic Algorithm (thesis §3.3.5.4): elitism, rank-based roulette-wheel selection, uniform
// crossover and per-gene mutation. The first population is the starting point and popSize - 1
// of its neighbours; each generation keeps the nElite best and breeds the rest: two parents
// picked with probability proportional to their rank (the best has rank popSize), each gene from
// the second parent with probability pCrossover, each gene changed with probability pMutate by
// a random amount in its change range.
#include <algorithm>
#include <numeric>

#include "local_search.hpp"
#include "neighbourhood.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::optimizers;

class GeneticAlgorithm final : public Optimizer {
 public:
  static SettingsSchema schema() {
    return ChangeRanges::schema() + SettingsSchema{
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
        p_crossover_(c.settings.real("pCrossover")), random_(c.seed) {
    requireParameters(space_, "ga");
    if (n_elite_ >= pop_size_) {
      const Value& where = c.settings.at("nElite");
      throw InputError(where.where.describe() + ": 'nElite' = " + std::to_string(n_elite_) +
                       " must be smaller than 'popSize' = " + std::to_string(pop_size_));
    }
  }

  std::vector<ParameterVector> ask() override {
    std::vector<ParameterVector> batch;
    if (population_.empty()) {
      batch.push_back(initialPoint(space_));
      while (batch.size() < pop_size_) batch.push_back(neighbour(space_, batch[0], ranges_, random_));
      return batch;
    }
    // Ranked best first; weights popSize, popSize - 1, ..., 1.
    const std::size_t n = population_.size();
    const double total = static_cast<double>(n * (n + 1) / 2);
    auto pick = [&]() -> const ParameterVector& {
      double r = random_.uniform() * total;
      for (std::size_t k = 0; k < n; ++k) {
        r -= static_cast<double>(n - k);
        if (r < 0) return population_[k].x;
      }
      return population_.back().x;
    };
    while (batch.size() < pop_size_ - n_elite_) {
      const ParameterVector& first = pick();
      const ParameterVector& second = pick();
      ParameterVector child = first;
      for (std::size_t i = 0; i < child.size(); ++i) {
        if (random_.chance(p_crossover_)) child[i] = second[i];
        if (random_.chance(p_mutate_)) child[i] += random_.uniform(ranges_.lower(space_[i]), ranges_.upper(space_[i]));
      }
      batch.push_back(clampToBounds(space_, child));
    }
    return batch;
  }

  void tell(const std::vector<ParameterVector>& candidates, const std::vector<double>& fitness) override {
    std::vector<Scored> next;
    for (std::size_t k = 0; k < n_elite_ && k < population_.size(); ++k) next.push_back(population_[k]);
    for (std::size_t i = 0; i < candidates.size(); ++i) next.push_back({candidates[i], fitness[i]});
    std::stable_sort(next.begin(), next.end(), [](const Scored& a, const Scored& b) { return a.fitness > b.fitness; });
    population_ = std::move(next);
    ++generation_;
  }

  std::string status() const override {
    return "generation=" + std::to_string(generation_) +
           (population_.empty() ? "" : " best=" + precise(population_.front().fitness));
  }

 private:
  SearchSpace space_;
  ChangeRanges ranges_;
  std::size_t pop_size_, n_elite_;
  double p_mutate_, p_crossover_;
  Random random_;
  std::vector<Scored> population_;  // best first
  std::size_t generation_ = 0;
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(GeneticAlgorithm, "ga", "1.0.0",
                            "Genetic Algorithm (thesis): elitism, rank roulette, uniform crossover, mutation")
