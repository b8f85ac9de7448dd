// pagmo2's algorithms as a SkillForge optimizer. pagmo drives its own loop (evolve() calls the
// problem's fitness when it wants a value); SkillForge's kernel asks and tells. The bridge runs
// evolve() on a thread of its own whose fitness call hands the point to ask() and waits for
// tell(): the two threads take strict turns, so a run is as deterministic as pagmo itself.
//
// pagmo minimizes and SkillForge maximizes, so pagmo sees -fitness; a failed experiment
// (-infinity) is the worst finite value, which every pagmo algorithm can rank. When an algorithm
// stops by its own criteria (CMA-ES converged, simulated annealing's schedule spent), the bridge
// restarts it on a fresh population that keeps the best point found so far.
//
// A population (the first, and each restart's) is the start (or the best) and points spread
// around it by a Gaussian of sigma0 times each parameter's scale, its typical change: a
// behaviour's bounds are far wider than the region where it still works (a kick drawn from its
// joints' ranges falls). sigma0 = 0 draws them uniformly in the bounds, as pagmo does.
#include <algorithm>
#include <cmath>

#include <pagmo/algorithm.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <skillforge/skillforge.hpp>

#include "library_turns.hpp"
#include "neighbourhood.hpp"
#include "pagmo_algorithms.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::optimizers;

constexpr double kFailedForPagmo = 1e300;

// pagmo's user-defined problem: every fitness call goes to the kernel through Turns.
struct BridgedProblem {
  Turns* turns = nullptr;
  pagmo::vector_double lower, upper;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return {turns->evaluate(x)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lower, upper}; }
  std::string get_name() const { return "SkillForge problem"; }
};

class PagmoBridge final : public Optimizer {
 public:
  static SettingsSchema schema() {
    return {
        {"pagmoAlgorithm", Value("cmaes"), "which pagmo2 algorithm: " + algorithmNames(" | ")},
        {"popSize", Value(0), "population size (0: the algorithm's default; 4 + 3 ln n for cmaes and xnes)", 0, 100000},
        {"sigma0", Value(1.0),
         "a population's spread around the start (or the best), in units of each parameter's scale (0: uniform in the bounds)",
         0, 1e6},
        {"annealingEvaluations", Value(0),
         "sa_corana: evaluations one annealing schedule spends (0: pagmo's default, 200 x parameters)", 0, 1e12},
    };
  }

  explicit PagmoBridge(const OptimizerContext& c)
      : space_(requireParameters(c.space, "pagmo")), seed_(c.seed), sigma0_(c.settings.real("sigma0")),
        spread_(splitMix64(c.seed ^ 0x5eedULL)), info_(algorithmOf(c.settings.at("pagmoAlgorithm"))),
        library_("pagmo's " + info_->name, kFailedForPagmo) {
    annealing_evaluations_ = static_cast<std::size_t>(c.settings.integer("annealingEvaluations"));
    const Value& pop = c.settings.at("popSize");
    population_ = static_cast<unsigned>(pop.asInt());
    if (population_ == 0)
      population_ = info_->default_population != 0
                        ? info_->default_population
                        : 4u + static_cast<unsigned>(std::floor(3 * std::log(static_cast<double>(space_.size()))));
    if (population_ < info_->min_population)
      throw InputError(pop.where.describe() + ": pagmo's " + info_->name + " needs popSize >= " +
                       std::to_string(info_->min_population) + ", not " + std::to_string(population_));
  }

  std::vector<ParameterVector> ask() override {
    return {library_.ask(space_, [this](Turns& turns) { runPagmo(turns); })};
  }
  void tell(const std::vector<ParameterVector>&, const std::vector<double>& fitness) override { library_.tell(fitness[0]); }
  bool done() const override { return library_.done(); }

  std::string status() const override {
    return "pagmo=" + info_->name + " restarts=" + std::to_string(library_.restarts());
  }

 private:
  static const PagmoAlgorithmInfo* algorithmOf(const Value& algorithm) {
    const PagmoAlgorithmInfo* info = findPagmoAlgorithm(algorithm.asString());
    if (info == nullptr)
      throw InputError(algorithm.where.describe() + ": unknown pagmoAlgorithm '" + algorithm.asString() +
                       "' (available: " + algorithmNames(", ") + ")");
    return info;
  }

  static std::string algorithmNames(const std::string& separator) {
    std::string names;
    for (const auto& a : pagmoAlgorithms()) names += (names.empty() ? "" : separator) + a.name;
    return names;
  }

  // pagmo's seeds are 32-bit; each restart gets its own, all derived from the run's seed.
  unsigned pagmoSeed(std::uint64_t k) const {
    return static_cast<unsigned>(splitMix64(seed_ + kSplitMix64Increment * (k + 1)) >> 32);
  }

  // A new member of `pop` near `centre` (sigma0 > 0) or anywhere in the bounds. On pagmo's thread.
  pagmo::vector_double around(const pagmo::population& pop, const pagmo::vector_double& centre) {
    if (sigma0_ == 0) return pop.random_decision_vector();
    ParameterVector x = centre;
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += spread_.normal(0, sigma0_ * typicalChange(space_[i]));
    return clampToBounds(space_, x);
  }

  // On pagmo's thread.
  void runPagmo(Turns& turns) {
    BridgedProblem udp{&turns, {}, {}};
    for (const auto& p : space_) {
      udp.lower.push_back(p.lower);
      udp.upper.push_back(p.upper);
    }
    const pagmo::problem problem(udp);
    pagmo::population pop(problem, 0u, pagmoSeed(0));
    pop.push_back(initialPoint(space_));  // the behaviour as given is the first point tried
    while (pop.size() < population_) pop.push_back(around(pop, initialPoint(space_)));
    for (std::uint64_t run = 0;; ++run) {
      const std::size_t before = turns.evaluations();
      pop = makePagmoAlgorithm(info_->name, pagmoSeed(2 * run + 1), space_.size(), annealing_evaluations_)
                .evolve(pop);
      if (turns.evaluations() == before && run > 0) break;  // a fresh population made no progress either
      // Converged or its schedule spent: restart around nothing but the best point found.
      pagmo::population fresh(problem, 0u, pagmoSeed(2 * run + 2));
      fresh.push_back(pop.champion_x(), pop.champion_f());
      while (fresh.size() < population_) fresh.push_back(around(fresh, pop.champion_x()));
      pop = std::move(fresh);
      library_.countRestart();
    }
  }

  SearchSpace space_;
  std::uint64_t seed_;
  double sigma0_;
  Random spread_;  // draws the populations around a centre; only pagmo's thread uses it
  const PagmoAlgorithmInfo* info_;
  unsigned population_ = 0;
  std::size_t annealing_evaluations_ = 0;
  LibraryThread library_;  // last: its thread reads the members above
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(PagmoBridge, "pagmo", "1.0.0",
                            "pagmo2's algorithms (cmaes, de, pso, sga, sa_corana, ...) through ask/tell")
