#include "planning/plan_svg.hpp"

#include "skillforge/world.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace skillforge::kernel {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct View {
  double x0, y0, scale;  // field metres to pixels, y up
  double px(double x) const { return (x - x0) * scale + 40; }
  double py(double y, double height) const { return height - 40 - (y - y0) * scale; }
};

void arrow(std::ostringstream& out, const View& v, double h, const PlanPose& p, double length, const char* colour,
           double width) {
  const double t = p.theta_deg * kPi / 180;
  const double x1 = v.px(p.x_m), y1 = v.py(p.y_m, h);
  const double x2 = v.px(p.x_m + length * std::cos(t)), y2 = v.py(p.y_m + length * std::sin(t), h);
  out << "<line x1='" << x1 << "' y1='" << y1 << "' x2='" << x2 << "' y2='" << y2 << "' stroke='" << colour
      << "' stroke-width='" << width << "'/>\n";
  out << "<circle cx='" << x1 << "' cy='" << y1 << "' r='" << width * 1.5 << "' fill='" << colour << "'/>\n";
}

}  // namespace

std::string renderPlanSvg(const PlanningSpec& spec, const PlanOutcome& o, const std::string& title,
                          const std::vector<PlanPose>* executed, const std::string& summary) {
  double lo_x = std::min(spec.start.x_m, spec.goal.x_m), hi_x = std::max(spec.start.x_m, spec.goal.x_m);
  double lo_y = std::min(spec.start.y_m, spec.goal.y_m), hi_y = std::max(spec.start.y_m, spec.goal.y_m);
  auto include = [&](double x, double y, double margin) {
    lo_x = std::min(lo_x, x - margin), hi_x = std::max(hi_x, x + margin);
    lo_y = std::min(lo_y, y - margin), hi_y = std::max(hi_y, y + margin);
  };
  for (const auto& p : o.poses) include(p.x_m, p.y_m, 0.3);
  if (executed)
    for (const auto& p : *executed) include(p.x_m, p.y_m, 0.3);
  for (const auto& ob : spec.obstacles) include(ob.x_m, ob.y_m, spec.obstacle_radius_m);
  include(spec.ball.x_m, spec.ball.y_m, 0.3);
  include(spec.start.x_m, spec.start.y_m, 0.5);
  include(spec.goal.x_m, spec.goal.y_m, 0.5);
  const double width = 900;
  const double scale = (width - 80) / std::max(hi_x - lo_x, 1e-3);
  const double height = std::max(300.0, (hi_y - lo_y) * scale + 110);
  const View v{lo_x, lo_y, scale};

  std::ostringstream out;
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
      << "' font-family='sans-serif' font-size='13'>\n";
  out << "<rect width='100%' height='100%' fill='#3a7d3a'/>\n";
  // A grid every metre, like the field's lines.
  for (double x = std::ceil(lo_x); x <= hi_x; x += 1)
    out << "<line x1='" << v.px(x) << "' y1='0' x2='" << v.px(x) << "' y2='" << height
        << "' stroke='#5a9d5a' stroke-width='1'/>\n<text x='" << v.px(x) + 2 << "' y='" << height - 24
        << "' fill='#dfe'>" << x << "</text>\n";
  for (double y = std::ceil(lo_y); y <= hi_y; y += 1)
    out << "<line x1='0' y1='" << v.py(y, height) << "' x2='" << width << "' y2='" << v.py(y, height)
        << "' stroke='#5a9d5a' stroke-width='1'/>\n<text x='4' y='" << v.py(y, height) - 2 << "' fill='#dfe'>" << y
        << "</text>\n";
  for (const auto& ob : spec.obstacles) {
    out << "<circle cx='" << v.px(ob.x_m) << "' cy='" << v.py(ob.y_m, height) << "' r='"
        << spec.obstacle_radius_m * scale << "' fill='#d62728' fill-opacity='0.18' stroke='#d62728'/>\n";
    out << "<circle cx='" << v.px(ob.x_m) << "' cy='" << v.py(ob.y_m, height) << "' r='" << 0.1 * scale
        << "' fill='#d62728'/>\n";
  }
  out << "<circle cx='" << v.px(spec.ball.x_m) << "' cy='" << v.py(spec.ball.y_m, height) << "' r='"
      << std::max(3.0, kBallRadius_m * scale) << "' fill='white' stroke='black'/>\n";
  // The path, and the heading after each action.
  out << "<polyline fill='none' stroke='#ffd92f' stroke-width='2' points='";
  for (const auto& p : o.poses) out << v.px(p.x_m) << ',' << v.py(p.y_m, height) << ' ';
  out << "'/>\n";
  for (const auto& p : o.poses) arrow(out, v, height, p, 0.12, "#ffd92f", 1.5);
  if (executed && !executed->empty()) {
    out << "<polyline fill='none' stroke='#17becf' stroke-width='2.5' points='";
    for (const auto& p : *executed) out << v.px(p.x_m) << ',' << v.py(p.y_m, height) << ' ';
    out << "'/>\n";
    arrow(out, v, height, executed->back(), 0.25, "#17becf", 2.5);
  }
  arrow(out, v, height, spec.start, 0.4, "#1f77b4", 3);
  arrow(out, v, height, spec.goal, 0.4, "#111111", 3);
  out << "<text x='10' y='20' fill='white' font-size='15'>" << title << ": " << o.actions.size() << " actions, "
      << o.predicted_duration_s << " s predicted, " << (o.reached_goal ? "goal reached" : "nearest to the goal")
      << ", " << o.expanded << " expanded</text>\n";
  double line = 40;
  if (!summary.empty()) {
    out << "<text x='10' y='40' fill='white'>" << summary << "</text>\n";
    line = 60;
  }
  out << "<text x='10' y='" << line << "' fill='white'>blue: start, black: goal, yellow: predicted path and headings, "
      << (executed ? "cyan: executed path, " : "") << "red: obstacles and their radius</text>\n";
  out << "</svg>\n";
  return out.str();
}

}  // namespace skillforge::kernel
