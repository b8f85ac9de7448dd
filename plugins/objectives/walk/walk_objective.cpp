// The walking objective (issue #7): the agent's progress per second in the frame it started in,
// in the wanted direction, minus its drift in the others. A fall scores -1, so any walk that
// stays up beats any that falls (with endOnFall the experiment ends at the fall).
//   objective = { name = "walk"; want = "forward"; };
// With tiltWeight the torso's lean beyond tiltFree costs too: the optimizer then sees how near a
// fall came in every experiment, not only the falls themselves.
#include <algorithm>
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
        {"tiltWeight", Value(0.0), "score lost per degree the torso leaned beyond tiltFree: a fall is a rare event "
                                   "that a few experiments miss, a near fall shows in every one", 0},
        {"tiltFree", Value(15.0), "the lean (deg from upright) a walk may reach at no cost", 0, 90},
    };
  }

  explicit WalkObjective(const ObjectiveContext& c)
      : want_(c.settings.text("want")),
        turn_weight_(c.settings.real("turnWeight")),
        fall_score_(c.settings.real("fallScore")),
        tilt_weight_(c.settings.real("tiltWeight")),
        tilt_free_(c.settings.real("tiltFree")) {
    if (want_ != "forward" && want_ != "backward" && want_ != "left" && want_ != "right" && want_ != "turnLeft" &&
        want_ != "turnRight")
      throw InputError(c.settings.at("want").where.describe() + ": want = \"" + want_ + "\" is none of " + kWants);
  }

  double score(const ExperimentOutcome& e) override {
    if (e.fell) return fall_score_;
    return progress(e) - tilt_weight_ * std::max(0.0, e.max_tilt_deg - tilt_free_);
  }

 private:
  double progress(const ExperimentOutcome& e) const {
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

  std::string want_;
  double turn_weight_, fall_score_, tilt_weight_, tilt_free_;
};

}  // namespace

SKILLFORGE_OBJECTIVE_PLUGIN(WalkObjective, "walk", "1.0.0",
                            "Walk or turn: progress per second in the wanted direction minus drift; a fall scores -1")
