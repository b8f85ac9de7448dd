// NLopt's derivative-free local algorithms (BOBYQA, COBYLA, Subplex, Nelder-Mead) and CRS2 as a
// SkillForge optimizer (not PRAXIS: it ignores the bounds and returned NaN in a test). NLopt drives its own loop (optimize() calls the objective when
// it wants a value); the bridge runs it on a thread of its own and hands each point to ask()
// (library_turns.hpp), so a run is as deterministic as NLopt.
//
// NLopt minimizes, SkillForge maximizes: NLopt sees -fitness; a failed experiment (-infinity) is
// a large finite value, which BOBYQA's model survives better than an infinity. The initial step
// of each parameter is sigma0 times its typical change (the search space's scale), where NLopt's
// own default is a fraction of the bounds. When NLopt stops (its tolerance met), the bridge
// starts it again from the best point found, with the initial step again, so a run never ends
// before its budget; each start after the first is counted in the status.
#include <algorithm>
#include <cmath>

#include <nlopt.hpp>

#include <skillforge/skillforge.hpp>

#include "library_turns.hpp"
#include "neighbourhood.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::optimizers;

constexpr double kFailedForNlopt = 1e30;

struct NloptAlgorithm {
  const char* name;
  nlopt::algorithm id;
};
constexpr NloptAlgorithm kAlgorithms[] = {
    {"bobyqa", nlopt::LN_BOBYQA},         {"cobyla", nlopt::LN_COBYLA}, {"sbplx", nlopt::LN_SBPLX},
    {"neldermead", nlopt::LN_NELDERMEAD}, {"crs2_lm", nlopt::GN_CRS2_LM},
};

std::string algorithmNames(const std::string& separator) {
  std::string names;
  for (const auto& a : kAlgorithms) names += (names.empty() ? "" : separator) + std::string(a.name);
  return names;
}

class NloptBridge final : public Optimizer {
 public:
  static SettingsSchema schema() {
    return {
        {"nloptAlgorithm", Value("bobyqa"), "which NLopt algorithm: " + algorithmNames(" | ")},
        {"sigma0", Value(2.5), "initial step, in units of each parameter's scale (2.5: measured best in bench/optimizers)", 1e-12, 1e6},
        {"xtolRel", Value(1e-10), "NLopt stops (and the bridge starts it again) when a step changes x by less than this, relatively", 0,
         1},
    };
  }

  explicit NloptBridge(const OptimizerContext& c)
      : space_(requireParameters(c.space, "nlopt")), seed_(c.seed), sigma0_(c.settings.real("sigma0")), xtol_rel_(c.settings.real("xtolRel")),
        algorithm_(algorithmOf(c.settings.at("nloptAlgorithm"))),
        library_(std::string("NLopt's ") + algorithm_.name, kFailedForNlopt) {
    if (algorithm_.id == nlopt::LN_BOBYQA && space_.size() < 2)
      throw InputError(c.settings.at("nloptAlgorithm").where.describe() +
                       ": NLopt's bobyqa needs at least 2 parameters; use sbplx");
  }

  std::vector<ParameterVector> ask() override {
    return {library_.ask(space_, [this](Turns& turns) { runNlopt(turns); })};
  }
  void tell(const std::vector<ParameterVector>&, const std::vector<double>& fitness) override { library_.tell(fitness[0]); }
  bool done() const override { return library_.done(); }

  std::string status() const override {
    return std::string("nlopt=") + algorithm_.name + " restarts=" + std::to_string(library_.restarts());
  }

 private:
  static NloptAlgorithm algorithmOf(const Value& algorithm) {
    const auto* found = std::find_if(std::begin(kAlgorithms), std::end(kAlgorithms),
                                     [&](const NloptAlgorithm& a) { return algorithm.asString() == a.name; });
    if (found == std::end(kAlgorithms))
      throw InputError(algorithm.where.describe() + ": unknown nloptAlgorithm '" + algorithm.asString() +
                       "' (available: " + algorithmNames(", ") + ")");
    return *found;
  }

  static double objective(const std::vector<double>& x, std::vector<double>&, void* data) {
    return static_cast<Turns*>(data)->evaluate(x);
  }

  // On NLopt's thread.
  void runNlopt(Turns& turns) {
    std::vector<double> lower, upper, step;
    for (const auto& p : space_) {
      lower.push_back(p.lower);
      upper.push_back(p.upper);
      step.push_back(sigma0_ * typicalChange(p));
    }
    std::vector<double> x = initialPoint(space_), best = x;
    double best_f = HUGE_VAL;
    for (std::uint64_t run = 0;; ++run) {
      nlopt::opt opt(algorithm_.id, static_cast<unsigned>(space_.size()));
      opt.set_lower_bounds(lower);
      opt.set_upper_bounds(upper);
      opt.set_initial_step(step);
      opt.set_xtol_rel(xtol_rel_);
      opt.set_min_objective(objective, &turns);
      nlopt::srand(splitMix64(seed_ + kSplitMix64Increment * (run + 1)));  // crs2_lm draws
      const std::size_t before = turns.evaluations();
      double f = HUGE_VAL;
      try {
        opt.optimize(x, f);
      } catch (const nlopt::roundoff_limited&) {
        // as far as it can go: start again below
      } catch (const std::runtime_error&) {
        // Cancelled, thrown from the objective, reaches here as NLopt's "nlopt failure"
        if (!turns.cancelled()) throw;
      }
      if (turns.cancelled()) throw Cancelled{};
      f = opt.last_optimum_value();
      if (turns.evaluations() == before) break;  // NLopt would not start: never spin
      if (f < best_f) {
        best_f = f;
        best = x;
      }
      x = best;  // again from the best, with the first step
      library_.countRestart();
    }
  }

  SearchSpace space_;
  std::uint64_t seed_;
  double sigma0_, xtol_rel_;
  NloptAlgorithm algorithm_;
  LibraryThread library_;  // last: its thread reads the members above
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(NloptBridge, "nlopt", "1.0.0",
                            "NLopt's derivative-free algorithms (bobyqa, cobyla, sbplx, neldermead, crs2_lm) through ask/tell")
