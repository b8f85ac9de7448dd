#include "report/trajectory_plot.hpp"

#include <fstream>

#include "skillforge/error.hpp"

namespace skillforge::kernel {

CycleObserver TrajectoryPlot::observer() {
  return [this](const Simulator&, const Perception& p, const GroundTruth& g, const JointVelocities&) {
    // A new experiment starts when simulated time goes back (each one starts from a reset).
    if (experiments_.empty() || p.time_s < experiments_.back().last_time) experiments_.emplace_back();
    Paths& paths = experiments_.back();
    paths.last_time = p.time_s;
    paths.torso_x.push_back(g.torso_position_m.x);
    paths.torso_y.push_back(g.torso_position_m.y);
    paths.ball_x.push_back(g.ball_position_m.x);
    paths.ball_y.push_back(g.ball_position_m.y);
  };
}

void TrajectoryPlot::write(const std::filesystem::path& file) const {
  Chart chart;
  chart.title = title_ + ": paths seen from above";
  chart.x_label = "x (m, forward)";
  chart.y_label = "y (m, left)";
  const char* const torso_colours[] = {"#1f77b4", "#6baed6", "#08519c"};
  const char* const ball_colours[] = {"#d62728", "#fc9272", "#a50f15"};
  for (std::size_t k = 0; k < experiments_.size(); ++k) {
    const Paths& paths = experiments_[k];
    const std::string suffix = experiments_.size() > 1 ? " " + std::to_string(k) : "";
    chart.series.push_back({"torso" + suffix, torso_colours[k % 3], false, paths.torso_x, paths.torso_y});
    chart.series.push_back({"ball" + suffix, ball_colours[k % 3], false, paths.ball_x, paths.ball_y});
  }
  std::ofstream out(file);
  if (!out) throw InputError(file.string() + ": cannot write the plot");
  out << renderSvg(chart);
}

}  // namespace skillforge::kernel
