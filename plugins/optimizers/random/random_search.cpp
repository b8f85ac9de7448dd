// Uniform random search within the bounds: the baseline every other optimizer must beat, and
// the SDK's worked example of an optimizer plugin (docs/sdk.md walks through it).
#include <skillforge/skillforge.hpp>

namespace {

class RandomSearch final : public skillforge::Optimizer {
 public:
  static skillforge::SettingsSchema schema() {
    return {
        {"batch", skillforge::Value(10), "candidates per ask (evaluated in parallel)", 1, 100000},
        {"includeStart", skillforge::Value(true),
         "make the first candidate the starting point, so the result is never worse than it"},
    };
  }

  explicit RandomSearch(const skillforge::OptimizerContext& context)
      : space_(context.space),
        batch_(static_cast<std::size_t>(context.settings.integer("batch"))),
        include_start_(context.settings.flag("includeStart")),
        random_(context.seed) {
    if (space_.empty()) throw skillforge::InputError("random search needs at least one parameter");
  }

  std::vector<skillforge::ParameterVector> ask() override {
    std::vector<skillforge::ParameterVector> batch;
    batch.reserve(batch_);
    for (std::size_t k = 0; k < batch_; ++k) {
      if (include_start_ && asked_ == 0 && k == 0) {
        batch.push_back(skillforge::initialPoint(space_));
        continue;
      }
      skillforge::ParameterVector x(space_.size());
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = random_.uniform(space_[i].lower, space_[i].upper);
      batch.push_back(std::move(x));
    }
    ++asked_;
    return batch;
  }

  void tell(const std::vector<skillforge::ParameterVector>&, const std::vector<double>&) override {}

 private:
  skillforge::SearchSpace space_;
  std::size_t batch_;
  bool include_start_;
  skillforge::Random random_;
  std::size_t asked_ = 0;
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(RandomSearch, "random", "1.0.0",
                            "Uniform random search within the bounds (seeded): the baseline")
