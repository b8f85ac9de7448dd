// Hill Climbing Random (thesis §3.3.5.1): each iteration tries `batch` random neighbours of the
// current solution and moves to the best of them if it is better. The neighbourhood is the
// thesis's with `thesis = true`, by default a few coordinates with adapted steps
// (adaptive_neighbourhood.hpp).
#include "adaptive_neighbourhood.hpp"
#include "local_search.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::optimizers;

class HillClimbingRandom final : public Optimizer {
 public:
  static SettingsSchema schema() {
    return Neighbourhood::schema() + Reevaluation::schema() +
           SettingsSchema{{"batch", Value(1), "neighbours tried per iteration (evaluated in parallel)", 1, 10000}};
  }
  explicit HillClimbingRandom(const OptimizerContext& c)
      : space_(c.space), neighbourhood_(c.settings, c.space), reevaluation_(Reevaluation::from(c.settings)),
        batch_(static_cast<std::size_t>(c.settings.integer("batch"))), random_(c.seed) {
    requireParameters(space_, "hcr");
    current_.x = initialPoint(space_);
  }

  std::vector<ParameterVector> ask() override {
    if (!started_ || reevaluation_.startIfDue()) return {current_.x};
    std::vector<ParameterVector> batch;
    for (std::size_t k = 0; k < batch_; ++k) batch.push_back(neighbourhood_.draw(space_, current_.x, random_));
    return batch;
  }

  void tell(const std::vector<ParameterVector>& candidates, const std::vector<double>& fitness) override {
    if (reevaluation_.pending) return reevaluation_.record(current_, fitness[0]);
    climb(current_, started_, neighbourhood_, candidates, fitness);
  }

  std::string status() const override {
    return "current=" + describe(current_.fitness) +
           (neighbourhood_.adapting() ? " step=" + describe(neighbourhood_.factor()) : "");
  }

 private:
  SearchSpace space_;
  Neighbourhood neighbourhood_;
  Reevaluation reevaluation_;
  std::size_t batch_;
  Random random_;
  Incumbent current_;
  bool started_ = false;
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(HillClimbingRandom, "hcr", "1.1.0",
                            "Hill Climbing Random (thesis): move to a better random neighbour")
