#include "planning/plan_replay.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace skillforge::kernel {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kObstacleBodyRadius_m = 0.15;  // an obstacle is a robot: about a NAO's footprint

Pose agentPose(double x, double y, double heading_deg) {
  const double half = heading_deg * kPi / 360;
  return {{x, y, 0}, std::cos(half), 0, 0, std::sin(half)};
}

double shortestTurn(double from_deg, double to_deg) { return std::remainder(to_deg - from_deg, 360.0); }

}  // namespace

Replay planReplay(const PlanJob& job, const PlanOutcome& plan) {
  Replay r;
  std::ostringstream title;
  title << job.name() << " (" << job.searchName() << "): " << plan.actions.size() << " actions, " << std::fixed
        << std::setprecision(1) << plan.predicted_duration_s << " s predicted";
  r.title = title.str();
  r.kind = "plan";
  r.bodies = {{"agent",
               {{BodyShape::Kind::Box, {0.12, 0.3, 0.5}, {0, 0, 0.25}}, {BodyShape::Kind::Box, {0.12, 0.05, 0.05}, {0.1, 0, 0.4}}}}};
  r.segments = {{0, "plan"}};
  const PlanningSpec& spec = job.spec();
  const Vec3 ball{spec.ball.x_m, spec.ball.y_m, kBallRadius_m};
  double t = 0;
  const auto add = [&](const PlanPose& p) {
    r.frames.push_back({t, ball, {agentPose(p.x_m, p.y_m, p.theta_deg)}});
    t += r.cycle_s;
  };
  if (!plan.poses.empty()) add(plan.poses.front());
  for (std::size_t a = 0; a < plan.actions.size() && a + 1 < plan.poses.size(); ++a) {
    const std::size_t index = job.domain().index(plan.actions[a]);
    const double duration = index < job.domain().actions.size() ? job.domain().actions[index].time_s : 1.0;
    const PlanPose &from = plan.poses[a], &to = plan.poses[a + 1];
    const int cycles = std::max(1, static_cast<int>(std::lround(duration / r.cycle_s)));
    for (int c = 1; c <= cycles; ++c) {
      const double s = static_cast<double>(c) / cycles;
      add({from.x_m + s * (to.x_m - from.x_m), from.y_m + s * (to.y_m - from.y_m),
           from.theta_deg + s * shortestTurn(from.theta_deg, to.theta_deg)});
    }
  }
  addPlanOverlay(r, spec, plan);
  return r;
}

void addPlanOverlay(Replay& r, const PlanningSpec& spec, const PlanOutcome& plan) {
  r.has_plan = true;
  for (const PlanPoint& o : spec.obstacles) r.plan.obstacles.push_back({o.x_m, o.y_m, kObstacleBodyRadius_m, spec.obstacle_radius_m});
  for (const PlanPose& p : plan.poses) r.plan.path.push_back({p.x_m, p.y_m, p.theta_deg});
  r.plan.goal = {spec.goal.x_m, spec.goal.y_m, spec.goal.theta_deg};
}

}  // namespace skillforge::kernel
