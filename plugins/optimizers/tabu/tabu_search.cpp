// Tabu Search (thesis §3.3.5.2): Hill Climbing Random that never evaluates a solution like one
// it has already tried. The tried solutions are kept in a list of `listsize` (oldest out first).
//
// "Like": with `thesis = true`, the thesis compared solutions by the sum of their differences
// under a threshold (similarity = "sum"), or, in this project's fix, by every parameter differing
// by less than `threshold` of its step (similarity = "normalized"). In 5 or more dimensions
// neither test ever fires (some coordinate always differs by more), so the search was hcr's,
// bit for bit. By default a neighbour is tabu when its distance to a tried solution, in units of
// the current step (the adaptive neighbourhood's), is under `tabuRadius`: a neighbour that barely
// moves away from a tried point is drawn again, in any dimension.
#include <cmath>
#include <deque>

#include "adaptive_neighbourhood.hpp"
#include "local_search.hpp"

namespace {
using namespace skillforge;
using namespace skillforge::optimizers;

class TabuSearch final : public Optimizer {
 public:
  static SettingsSchema schema() {
    return Neighbourhood::schema() + Reevaluation::schema() + SettingsSchema{
        {"batch", Value(1), "neighbours tried per iteration (evaluated in parallel)", 1, 10000},
        {"listsize", Value(1000), "how many tried solutions the tabu list keeps", 1, 1000000},
        {"similarity", Value("normalized"),
         "\"normalized\": alike when every parameter differs by less than threshold x its step; "
         "\"sum\": the thesis's test, alike when the sum of the differences is under threshold"},
        {"threshold", Value(0.05), "with thesis = true: how close two solutions must be to count as the same", 0, 1e9},
        {"tabuRadius", Value(1.0),
         "without thesis: a neighbour closer than this many steps (Euclidean, in step units) to a tried solution is tabu",
         0, 1e9},
        {"maxTries", Value(100), "neighbours drawn before accepting a tabu one anyway", 1, 100000},
    };
  }
  explicit TabuSearch(const OptimizerContext& c)
      : space_(c.space), neighbourhood_(c.settings, c.space),
        reevaluation_(Reevaluation::from(c.settings)), batch_(static_cast<std::size_t>(c.settings.integer("batch"))),
        listsize_(static_cast<std::size_t>(c.settings.integer("listsize"))),
        threshold_(c.settings.real("threshold")), radius_(c.settings.real("tabuRadius")),
        max_tries_(static_cast<int>(c.settings.integer("maxTries"))), random_(c.seed) {
    requireParameters(space_, "tabu");
    const Value& similarity = c.settings.at("similarity");
    if (similarity.asString() != "normalized" && similarity.asString() != "sum")
      throw InputError(similarity.where.describe() + ": 'similarity' must be \"normalized\" or \"sum\", not \"" +
                       similarity.asString() + "\"");
    sum_test_ = similarity.asString() == "sum";
    current_.x = initialPoint(space_);
  }

  std::vector<ParameterVector> ask() override {
    if (!started_ || reevaluation_.startIfDue()) return {current_.x};  // already on the tabu list
    std::vector<ParameterVector> batch;
    for (std::size_t k = 0; k < batch_; ++k) {
      ParameterVector y;
      int tries = 0;
      do {
        y = neighbourhood_.draw(space_, current_.x, random_);
      } while (isTabu(y, batch) && ++tries < max_tries_);
      if (tries > 0) rejected_ += tries;
      batch.push_back(std::move(y));
    }
    return batch;
  }

  void tell(const std::vector<ParameterVector>& candidates, const std::vector<double>& fitness) override {
    if (reevaluation_.pending) return reevaluation_.record(current_, fitness[0]);
    for (const auto& x : candidates) {
      tabu_.push_back(x);
      if (tabu_.size() > listsize_) tabu_.pop_front();
    }
    climb(current_, started_, neighbourhood_, candidates, fitness);
  }

  std::string status() const override {
    return "current=" + describe(current_.fitness) + " tabu=" + std::to_string(tabu_.size()) +
           " rejected=" + std::to_string(rejected_) +
           (neighbourhood_.adapting() ? " step=" + describe(neighbourhood_.factor()) : "");
  }

 private:
  bool alike(const ParameterVector& a, const ParameterVector& b) const {
    if (!neighbourhood_.thesis()) {
      double squares = 0;
      const double limit = radius_ * radius_;
      for (std::size_t i = 0; i < a.size() && squares < limit; ++i) {
        const double d = (a[i] - b[i]) / neighbourhood_.step(i);
        squares += d * d;
      }
      return squares < limit;
    }
    if (sum_test_) {
      double sum = 0;
      for (std::size_t i = 0; i < a.size(); ++i) sum += std::abs(a[i] - b[i]);
      return sum < threshold_;
    }
    for (std::size_t i = 0; i < a.size(); ++i)
      // Measured in the current step, so an adapted neighbourhood does not become all tabu.
      if (std::abs(a[i] - b[i]) >= threshold_ * neighbourhood_.step(i)) return false;
    return true;
  }
  bool isTabu(const ParameterVector& y, const std::vector<ParameterVector>& batch) const {
    for (const auto& x : tabu_)
      if (alike(x, y)) return true;
    for (const auto& x : batch)
      if (alike(x, y)) return true;
    return false;
  }

  SearchSpace space_;
  Neighbourhood neighbourhood_;
  Reevaluation reevaluation_;
  std::size_t batch_, listsize_;
  double threshold_, radius_;
  int max_tries_;
  bool sum_test_ = false;
  Random random_;
  Incumbent current_;
  bool started_ = false;
  std::deque<ParameterVector> tabu_;
  std::uint64_t rejected_ = 0;
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(TabuSearch, "tabu", "1.1.0",
                            "Tabu Search (thesis): Hill Climbing Random that never retries a solution")
