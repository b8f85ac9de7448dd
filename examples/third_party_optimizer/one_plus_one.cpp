// A (1+1) evolution strategy with the 1/5th success rule: one parent, one Gaussian child per
// iteration; the step size grows after a success and shrinks after a failure so that about
// one child in five succeeds. Written against the SkillForge SDK alone.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <skillforge/skillforge.hpp>

namespace {

class OnePlusOne final : public skillforge::Optimizer {
 public:
  static skillforge::SettingsSchema schema() {
    return {
        {"initialStep", skillforge::Value(0.2), "first step size, as a fraction of each range", 1e-9, 1},
        {"minStep", skillforge::Value(1e-8), "done once the step falls below this fraction", 0, 1},
    };
  }

  explicit OnePlusOne(const skillforge::OptimizerContext& context)
      : space_(context.space),
        step_(context.settings.real("initialStep")),
        min_step_(context.settings.real("minStep")),
        random_(context.seed),
        parent_(skillforge::initialPoint(space_)) {}

  std::vector<skillforge::ParameterVector> ask() override {
    if (!has_parent_fitness_) return {parent_};
    skillforge::ParameterVector child = parent_;
    for (std::size_t i = 0; i < child.size(); ++i)
      child[i] += step_ * (space_[i].upper - space_[i].lower) * random_.normal();
    return {skillforge::clampToBounds(space_, child)};
  }

  void tell(const std::vector<skillforge::ParameterVector>& candidates,
            const std::vector<double>& fitness) override {
    if (!has_parent_fitness_) {
      parent_fitness_ = fitness[0];
      has_parent_fitness_ = true;
      return;
    }
    const bool success = fitness[0] > parent_fitness_;
    if (success) {
      parent_ = candidates[0];
      parent_fitness_ = fitness[0];
    }
    // exp(0.8) on success, exp(-0.2) on failure: balanced at a 1/5 success rate.
    step_ *= std::exp(success ? 0.8 : -0.2);
    step_ = std::min(step_, 0.5);
  }

  bool done() const override { return step_ < min_step_; }

  std::string status() const override {
    std::ostringstream out;
    out << "step=" << step_;
    return out.str();
  }

 private:
  skillforge::SearchSpace space_;
  double step_, min_step_;
  skillforge::Random random_;
  skillforge::ParameterVector parent_;
  double parent_fitness_ = 0;
  bool has_parent_fitness_ = false;
};

}  // namespace

SKILLFORGE_OPTIMIZER_PLUGIN(OnePlusOne, "one_plus_one", "1.0.0",
                            "(1+1) evolution strategy with the 1/5th success rule (third-party example)")
