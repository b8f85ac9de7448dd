#include "planning_problem.hpp"

#include <algorithm>
#include <cmath>

#include "skillforge/error.hpp"

namespace skillforge::kernel {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHasBallDistance_m = 0.3, kHasBallBearing_deg = 30, kAlignedBearing_deg = 10;

double distance(double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by); }

double normalizeHeading(double deg) {
  deg = std::fmod(deg, 360.0);
  if (deg > 180) deg -= 360;
  if (deg <= -180) deg += 360;
  return deg;
}

// The ball's bearing from the agent's heading, degrees.
double ballBearing(const PlanningProblem::State& s) {
  const double to_ball = std::atan2(s.ball.y_m - s.agent.y_m, s.ball.x_m - s.agent.x_m) * 180 / kPi;
  return headingDifference(to_ball, s.agent.theta_deg);
}

}  // namespace

double timeBetweenStates(double distance_m, double min_speed_m_s) { return distance_m / min_speed_m_s; }
double normalizedCost(double sum_s, double between_s) { return sum_s / between_s; }
double distanceHeuristic(double distance_m, double start_distance_m) { return distance_m / start_distance_m; }
double orientationHeuristic(double difference_deg, double worst_deg) { return difference_deg / worst_deg; }
double obstaclePenalty(double d, double r) { return d <= r ? (r * r - d * d) / (r * r) : 0.0; }
double obstaclesPenalty(const PlanPoint& at, const std::vector<PlanPoint>& obstacles, double r) {
  double total = 0;
  for (const PlanPoint& o : obstacles) total += obstaclePenalty(distance(at.x_m, at.y_m, o.x_m, o.y_m), r);
  return total;
}

double headingDifference(double a_deg, double b_deg) { return std::abs(normalizeHeading(a_deg - b_deg)); }

PlanningProblem::PlanningProblem(const PlanningDomain& domain, const PlanningSpec& spec)
    : domain_(domain), spec_(spec) {
  double slowest_speed = INFINITY, slowest_turn = INFINITY;
  for (const PlanAction& a : domain.actions) {
    const double d = std::hypot(a.dx_m, a.dy_m), turn = std::abs(a.dtheta_deg);
    if (d > 0) {
      slowest_speed = std::min(slowest_speed, d / a.time_s);
      fastest_speed_m_s_ = std::max(fastest_speed_m_s_, d / a.time_s);
    }
    if (turn > 0) {
      slowest_turn = std::min(slowest_turn, turn / a.time_s);
      fastest_turn_deg_s_ = std::max(fastest_turn_deg_s_, turn / a.time_s);
    }
    combined_moves_ = combined_moves_ || (d > 0 && turn > 0);
  }
  State start;
  start.agent = spec.start;
  start.ball = spec.ball;
  start.last_action = spec.start_previous ? static_cast<std::int32_t>(*spec.start_previous) : -1;
  start_distance_m_ = std::max(stagedDistance(start), 1e-6);
  // Eq. 4.3 for the walk and for the turn, at the slowest speeds: the normalizer of eq. 4.4.
  const double walk = std::isfinite(slowest_speed) ? timeBetweenStates(start_distance_m_, slowest_speed) : 0.0;
  const double turn = std::isfinite(slowest_turn)
                          ? headingDifference(spec.start.theta_deg, spec.goal.theta_deg) / slowest_turn
                          : 0.0;
  reference_time_s_ = std::max(walk + turn, 1.0);
  position_tolerance_m_ = std::max(spec.position_tolerance_m, spec.adaptive_fraction * start_distance_m_);
  if (spec_.key_position_m <= 0) spec_.key_position_m = position_tolerance_m_ / 2;
  if (spec_.key_orientation_deg <= 0) spec_.key_orientation_deg = spec.orientation_tolerance_deg / 2;
  states_.reserve(1 << 16);
  std::vector<std::vector<bool>> classes;
  for (int last = -1; last < static_cast<int>(domain.actions.size()); ++last) {
    std::vector<bool> follows;
    for (const PlanAction& a : domain.actions)
      follows.push_back(a.previous.empty() ||
                        (last >= 0 && std::find(a.previous.begin(), a.previous.end(), std::size_t(last)) != a.previous.end()));
    auto it = std::find(classes.begin(), classes.end(), follows);
    if (it == classes.end()) it = classes.insert(classes.end(), follows);
    // With a switch cost the cost of what follows depends on the last action itself.
    follow_class_.push_back(spec.switch_cost_s > 0 ? last + 1 : it - classes.begin());
  }
}

StateId PlanningProblem::initial() {
  states_.clear();
  State start;
  start.agent = spec_.start;
  start.agent.theta_deg = normalizeHeading(start.agent.theta_deg);
  start.ball = spec_.ball;
  start.last_action = spec_.start_previous ? static_cast<std::int32_t>(*spec_.start_previous) : -1;
  states_.push_back(start);
  return 0;
}

bool PlanningProblem::allowed(const State& s, std::size_t action) const {
  const PlanAction& a = domain_.actions[action];
  if (!a.previous.empty()) {
    if (s.last_action < 0) return false;  // it must follow one of them, and nothing came before
    if (std::find(a.previous.begin(), a.previous.end(), std::size_t(s.last_action)) == a.previous.end()) return false;
  }
  if (a.preconditions.empty()) return true;
  const double bearing = ballBearing(s);
  const double to_ball = distance(s.agent.x_m, s.agent.y_m, s.ball.x_m, s.ball.y_m);
  for (Precondition p : a.preconditions) {
    if (p == Precondition::HasTheBall && !(to_ball <= kHasBallDistance_m && bearing <= kHasBallBearing_deg)) return false;
    if (p == Precondition::AlignedWBall && !(bearing <= kAlignedBearing_deg)) return false;
  }
  return true;
}

void PlanningProblem::successors(StateId id, std::vector<Successor>& out) {
  const State s = states_[id];  // a copy: push_back below may move the vector
  const double c = std::cos(s.agent.theta_deg * kPi / 180), sn = std::sin(s.agent.theta_deg * kPi / 180);
  for (std::size_t k = 0; k < domain_.actions.size(); ++k) {
    if (!allowed(s, k)) continue;
    const PlanAction& a = domain_.actions[k];
    State next = s;
    next.agent.x_m += a.dx_m * c - a.dy_m * sn;
    next.agent.y_m += a.dx_m * sn + a.dy_m * c;
    next.agent.theta_deg = normalizeHeading(s.agent.theta_deg + a.dtheta_deg);
    next.ball.x_m += a.ball_dx_m * c - a.ball_dy_m * sn;
    next.ball.y_m += a.ball_dx_m * sn + a.ball_dy_m * c;
    next.last_action = static_cast<std::int32_t>(k);
    const bool switches = s.last_action >= 0 && static_cast<std::size_t>(s.last_action) != k;
    const double cost = normalizedCost(a.time_s + (switches ? spec_.switch_cost_s : 0.0), reference_time_s_) +
                        spec_.obstacle_weight *
                            obstaclesPenalty({next.agent.x_m, next.agent.y_m}, spec_.obstacles, spec_.obstacle_radius_m);
    states_.push_back(next);
    out.push_back({static_cast<StateId>(states_.size() - 1), static_cast<ActionId>(k), cost});
  }
}

double PlanningProblem::stagedDistance(const State& s) const {
  if (!spec_.ball_goal) return distance(s.agent.x_m, s.agent.y_m, spec_.goal.x_m, spec_.goal.y_m);
  const PlanPoint& b = *spec_.ball_goal;
  if (distance(s.ball.x_m, s.ball.y_m, b.x_m, b.y_m) <= spec_.ball_tolerance_m)
    return distance(s.agent.x_m, s.agent.y_m, spec_.goal.x_m, spec_.goal.y_m);
  // §4.2.3: to the ball (d1), the ball to its goal (d2), then from there to the agent's goal (d3).
  return distance(s.agent.x_m, s.agent.y_m, s.ball.x_m, s.ball.y_m) + distance(s.ball.x_m, s.ball.y_m, b.x_m, b.y_m) +
         distance(b.x_m, b.y_m, spec_.goal.x_m, spec_.goal.y_m);
}

double PlanningProblem::heuristic(StateId id) {
  const State& s = states_[id];
  const double d = std::max(0.0, stagedDistance(s) - position_tolerance_m_);
  const double turn = std::max(0.0, headingDifference(s.agent.theta_deg, spec_.goal.theta_deg) - spec_.orientation_tolerance_deg);
  if (spec_.heuristic == PlanHeuristic::Thesis) {
    // Orientation matters once the agent is near: its weight goes from 0 far away to 1 at the goal.
    const double near = 1.0 / (1.0 + d / 0.5);
    return distanceHeuristic(d, start_distance_m_) + near * orientationHeuristic(turn);
  }
  const double walk_s = fastest_speed_m_s_ > 0 ? d / fastest_speed_m_s_ : 0.0;
  const double turn_s = fastest_turn_deg_s_ > 0 ? turn / fastest_turn_deg_s_ : 0.0;
  // Walking and turning are different actions, so their times add; an action doing both
  // could overlap them, then only the longer is a safe bound.
  return normalizedCost(combined_moves_ ? std::max(walk_s, turn_s) : walk_s + turn_s, reference_time_s_);
}

bool PlanningProblem::isGoal(StateId id) {
  const State& s = states_[id];
  if (distance(s.agent.x_m, s.agent.y_m, spec_.goal.x_m, spec_.goal.y_m) > position_tolerance_m_) return false;
  if (headingDifference(s.agent.theta_deg, spec_.goal.theta_deg) > spec_.orientation_tolerance_deg) return false;
  if (spec_.ball_goal &&
      distance(s.ball.x_m, s.ball.y_m, spec_.ball_goal->x_m, spec_.ball_goal->y_m) > spec_.ball_tolerance_m)
    return false;
  return true;
}

std::uint64_t PlanningProblem::key(StateId id) {
  const State& s = states_[id];
  auto cell = [](double v, double size) { return static_cast<std::int64_t>(std::floor(v / size)); };
  std::uint64_t h = 1469598103934665603ULL;
  for (const std::int64_t v : {cell(s.agent.x_m, spec_.key_position_m), cell(s.agent.y_m, spec_.key_position_m),
                               cell(s.agent.theta_deg + 180, spec_.key_orientation_deg),
                               cell(s.ball.x_m, spec_.key_position_m), cell(s.ball.y_m, spec_.key_position_m),
                               follow_class_[std::size_t(s.last_action + 1)]}) {
    h ^= static_cast<std::uint64_t>(v) + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace skillforge::kernel
