// The torso's and the ball's paths over the field, seen from above, as an SVG picture: what a
// kick or a walk did, at a glance.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiment/experiment.hpp"
#include "report/svg_chart.hpp"

namespace skillforge::kernel {

class TrajectoryPlot {
 public:
  explicit TrajectoryPlot(std::string title) : title_(std::move(title)) {}
  // Observes one experiment: call it for each, in turn.
  CycleObserver observer();
  // Throws InputError when the file cannot be written.
  void write(const std::filesystem::path& file) const;

 private:
  struct Paths {
    std::vector<double> torso_x, torso_y, ball_x, ball_y;
    double last_time = -1;
  };
  std::string title_;
  std::vector<Paths> experiments_;
};

}  // namespace skillforge::kernel
