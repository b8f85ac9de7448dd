#include "experiment/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace skillforge::kernel {

RunSummary summarize(const std::vector<ExperimentOutcome>& experiments) {
  RunSummary s;
  s.experiments = static_cast<int>(experiments.size());
  int n = 0;
  for (const ExperimentOutcome& d : experiments) {
    if (!d.failure.empty()) {
      ++s.failed;
      continue;
    }
    const double ball = std::hypot(d.ball_displacement_m.x, d.ball_displacement_m.y);
    s.ball_distance_min_m = n == 0 ? ball : std::min(s.ball_distance_min_m, ball);
    s.ball_distance_max_m = n == 0 ? ball : std::max(s.ball_distance_max_m, ball);
    s.ball_distance_mean_m += ball;
    s.agent_dx_mean_m += d.agent_displacement_m.x;
    s.agent_dy_mean_m += d.agent_displacement_m.y;
    s.agent_turn_mean_deg += d.agent_turn_deg;
    s.behaviour_duration_mean_s += d.behaviour_duration_s;
    s.fell += d.fell ? 1 : 0;
    ++n;
  }
  if (n > 0)
    for (double* mean : {&s.ball_distance_mean_m, &s.agent_dx_mean_m, &s.agent_dy_mean_m, &s.agent_turn_mean_deg,
                         &s.behaviour_duration_mean_s})
      *mean /= n;
  return s;
}

std::string describe(const RunSummary& s) {
  std::ostringstream out;
  const int measured = s.experiments - s.failed;
  out << std::fixed << std::setprecision(2) << "over " << measured << " experiments"
      << (s.failed ? " (" + std::to_string(s.failed) + " failed, left out)" : "") << ": fell in " << s.fell
      << ", ball " << s.ball_distance_mean_m << " m on average (" << s.ball_distance_min_m << " to "
      << s.ball_distance_max_m << ")\n"
      << "  agent displacement (" << s.agent_dx_mean_m << ", " << s.agent_dy_mean_m << ") m and turn "
      << std::setprecision(1) << s.agent_turn_mean_deg << " deg on average, in " << std::setprecision(2)
      << s.behaviour_duration_mean_s << " s of behaviour\n";
  return out.str();
}

}  // namespace skillforge::kernel
