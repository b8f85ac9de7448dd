// The thesis's distance kick objective (eq. 3.4): the ball `target` m forward, not to a side,
// quickly; 0 after a fall.
//   objective = { name = "distance_kick"; target = 5.0; };
//   (the thesis's objective = "distanceKick"; objectiveTarget = 5.0; is the same)
#include <skillforge/skillforge.hpp>

#include "thesis_fitness.hpp"

namespace {
using namespace skillforge;

class DistanceKick final : public Objective {
 public:
  static SettingsSchema schema() {
    return {requiredSetting("target", Value(0.0), "the distance to kick to, m (more than 0)")};
  }
  explicit DistanceKick(const ObjectiveContext& c) : target_m_(c.settings.real("target")) {
    if (!(target_m_ > 0))
      throw InputError(c.settings.at("target").where.describe() +
                       ": the distance kick needs a target distance of more than 0 m, not " +
                       std::to_string(target_m_));
  }
  double score(const ExperimentOutcome& e) override {
    return objectives::kickFitness(
        e, [this](double x, double y) { return std::pow(objectives::bell(x, target_m_), 2) * objectives::bell(y); });
  }

 private:
  double target_m_;
};

}  // namespace

SKILLFORGE_OBJECTIVE_PLUGIN(DistanceKick, "distance_kick", "1.0.0",
                            "The thesis's distance kick (eq. 3.4): the ball near a target distance forward, per second")
