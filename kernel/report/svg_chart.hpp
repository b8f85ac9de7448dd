// Small SVG line/scatter charts for run results (fitness curves, trajectories). A plotting
// library is not in Debian; these need axes, ticks, a legend and a few series, nothing more.
#pragma once

#include <string>
#include <vector>

namespace skillforge::kernel {

struct ChartSeries {
  std::string label;
  std::string colour;  // any SVG colour
  bool as_points = false;  // dots instead of a line
  std::vector<double> x, y;
};

struct Chart {
  std::string title, x_label, y_label;
  std::vector<ChartSeries> series;
  // Where the y axis starts and ends; NaN: fitted to the data. Values outside are drawn on
  // the edge, so one wild early point does not flatten the whole curve.
  double y_min, y_max;
  Chart();
};

std::string renderSvg(const Chart& chart, int width_px = 800, int height_px = 450);

}  // namespace skillforge::kernel
