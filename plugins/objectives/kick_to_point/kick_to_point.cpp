// An objective as a plugin: kick the ball to a point. The fitness is minus the distance (m)
// between where the ball went and the target, so it keeps pulling toward the target from any
// distance (the thesis's distance objective, eq. 3.4, is a bell that is nearly flat 2 m away),
// less a penalty for a fall and, optionally, for a slow kick.
//   objective = { name = "kick_to_point"; x = 5.0; y = 0.0; };
#include <cmath>

#include <skillforge/skillforge.hpp>

namespace {
using namespace skillforge;

class KickToPoint final : public Objective {
 public:
  static SettingsSchema schema() {
    return {
        {"x", Value(4.0), "where the ball should go, relative to where it lay: forward, m"},
        {"y", Value(0.0), "... and to the left, m"},
        {"fallPenalty", Value(5.0), "subtracted when the robot fell, m", 0},
        {"durationWeight", Value(0.0), "subtracted per second of the behaviour, m/s", 0},
    };
  }
  explicit KickToPoint(const ObjectiveContext& c)
      : x_(c.settings.real("x")), y_(c.settings.real("y")), fall_penalty_(c.settings.real("fallPenalty")),
        duration_weight_(c.settings.real("durationWeight")) {}

  double score(const ExperimentOutcome& e) override {
    const double miss = std::hypot(e.ball_displacement_m.x - x_, e.ball_displacement_m.y - y_);
    return -miss - (e.fell ? fall_penalty_ : 0.0) - duration_weight_ * e.behaviour_duration_s;
  }

 private:
  double x_, y_, fall_penalty_, duration_weight_;
};

}  // namespace

SKILLFORGE_OBJECTIVE_PLUGIN(KickToPoint, "kick_to_point", "1.0.0",
                            "Kick the ball to a point: minus the miss distance, a fall and slowness penalized")
