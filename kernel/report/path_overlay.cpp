#include "report/path_overlay.hpp"

#include <fstream>

#include "report/svg_chart.hpp"
#include "skillforge/error.hpp"

namespace skillforge::kernel {
namespace {

// Per run: torso, left foot, right foot, ball. Blues, then reds, then greens.
constexpr const char* kColours[][4] = {
    {"#08519c", "#4292c6", "#9ecae1", "#17becf"},
    {"#a50f15", "#ef3b2c", "#fc9272", "#ff7f0e"},
    {"#006d2c", "#41ab5d", "#a1d99b", "#bcbd22"},
};

}  // namespace

void writePathOverlay(const std::filesystem::path& file, const std::string& title, const std::vector<OverlaidRun>& runs) {
  Chart chart;
  chart.title = title + ": paths seen from above";
  chart.x_label = "x (m, forward)";
  chart.y_label = "y (m, left)";
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const auto& colours = kColours[r % 3];
    // The torso's entry says what the run is; the others only which run they belong to.
    ChartSeries torso{"torso, " + runs[r].tag + " = " + runs[r].label, colours[0], false, {}, {}};
    ChartSeries left{"left foot, " + runs[r].tag, colours[1], false, {}, {}};
    ChartSeries right{"right foot, " + runs[r].tag, colours[2], false, {}, {}};
    ChartSeries ball{"ball, " + runs[r].tag, colours[3], false, {}, {}};
    for (const GroundTruth& g : *runs[r].cycles)
      for (auto [series, at] : {std::pair{&torso, &g.torso_position_m}, std::pair{&left, &g.left_foot_m},
                                std::pair{&right, &g.right_foot_m}, std::pair{&ball, &g.ball_position_m}}) {
        series->x.push_back(at->x);
        series->y.push_back(at->y);
      }
    for (ChartSeries* series : {&torso, &left, &right, &ball}) chart.series.push_back(std::move(*series));
  }
  std::ofstream out(file);
  if (!out) throw InputError(file.string() + ": cannot write the plot");
  out << renderSvg(chart, 960, 600);
}

}  // namespace skillforge::kernel
