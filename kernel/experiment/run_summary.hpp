// What numExp experiments of one behaviour measured, together: how far the ball went on average
// and at worst, how often the robot fell, how far and how much it walked and turned. It is how a
// behaviour is validated before a match (`skillforge run` prints it after the experiments).
#pragma once

#include <string>
#include <vector>

#include "experiment/experiment.hpp"

namespace skillforge::kernel {

struct RunSummary {
  int experiments = 0, failed = 0, fell = 0;  // failed experiments are left out of the numbers
  double ball_distance_mean_m = 0, ball_distance_min_m = 0, ball_distance_max_m = 0;
  double agent_dx_mean_m = 0, agent_dy_mean_m = 0, agent_turn_mean_deg = 0, behaviour_duration_mean_s = 0;
};

RunSummary summarize(const std::vector<ExperimentOutcome>& experiments);

// Two lines: the ball, and the agent.
std::string describe(const RunSummary& s);

}  // namespace skillforge::kernel
