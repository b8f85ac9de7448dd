// The walking objective (issue #7): the agent's progress per second in the frame it started in,
// in the wanted direction, minus its drift in the others. A fall scores -1, so any walk that
// stays up beats any that falls (with endOnFall the experiment ends at the fall).
//   objective = { name = "walk"; want = "forward"; };
#include <cmath>
#include <string>

#include <skillforge/skillforge.hpp>

namespace {
using namespace skillforge;

constexpr double kPi = 3.14159265358979323846;
const char* const kWants = "forward, backward, left, right, turnLeft, turnRight";

class WalkObjective final : public Objective {
 public:
  static SettingsSchema schema() {
    return {
        {"want", Value("forward"), std::string("the motion to reward: ") + kWants},
        {"turnWeight", Value(0.005), "m/s that one deg/s of turn counts for: unwanted turn in a walk costs this, "
                                     "unwanted travel in a turn costs its inverse", 1e-6},
        {"fallScore", Value(-1.0), "the score of an experiment in which the agent fell"},
    };
  }

  explicit WalkObjective(const ObjectiveContext& c)
      : want_(c.settings.text("want")), turn_weight_(c.settings.real("turnWeight")), fall_score_(c.settings.real("fallScore")) {
    if (want_ != "forward" && want_ != "backward" && want_ != "left" && want_ != "right" && want_ != "turnLeft" &&
        want_ != "turnRight")
      throw InputError(c.settings.at("want").where.describe() + ": want = \"" + want_ + "\" is none of " + kWants);
  }

  double score(const ExperimentOutcome& e) override {
    if (e.fell) return fall_score_;
    const double t = std::max(e.behaviour_duration_s, kAgentCycle_s);
    const double h = e.agent_initial_orientation_deg * kPi / 180;
    const Vec3& d = e.agent_displacement_m;
    const double forward = (d.x * std::cos(h) + d.y * std::sin(h)) / t;       // m/s
    const double left = (-d.x * std::sin(h) + d.y * std::cos(h)) / t;         // m/s
    const double turn = e.agent_turn_deg / t;  // deg/s
    if (want_ == "forward") return forward - std::abs(left) - turn_weight_ * std::abs(turn);
    if (want_ == "backward") return -forward - std::abs(left) - turn_weight_ * std::abs(turn);
    if (want_ == "left") return left - std::abs(forward) - turn_weight_ * std::abs(turn);
    if (want_ == "right") return -left - std::abs(forward) - turn_weight_ * std::abs(turn);
    const double travel = std::hypot(forward, left) / turn_weight_;  // in deg/s
    return (want_ == "turnLeft" ? turn : -turn) - travel;
  }

 private:
  std::string want_;
  double turn_weight_, fall_score_;
};

}  // namespace

SKILLFORGE_OBJECTIVE_PLUGIN(WalkObjective, "walk", "1.0.0",
                            "Walk or turn: progress per second in the wanted direction minus drift; a fall scores -1")
