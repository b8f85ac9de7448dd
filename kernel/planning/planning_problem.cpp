#include "planning/planning_problem.hpp"

#include <algorithm>
#include <cmath>

#include "skillforge/error.hpp"

namespace skillforge::kernel {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSectors = 36;
constexpr double kSector_deg = 360.0 / kSectors;
constexpr double kHasBallDistance_m = 0.3, kHasBallBearing_deg = 30, kAlignedBearing_deg = 10;

// Field distances never overflow: sqrt is several times quicker than hypot in the search's loop.
double distance(double ax, double ay, double bx, double by) { return std::sqrt((ax - bx) * (ax - bx) + (ay - by) * (ay - by)); }

double normalizeHeading(double deg) {
  deg = std::fmod(deg, 360.0);
  if (deg > 180) deg -= 360;
  if (deg <= -180) deg += 360;
  return deg;
}

// headingDifference for headings already in [-180, 180]: no fmod in the heuristic's loop.
double nearHeadingDifference(double a_deg, double b_deg) {
  double d = a_deg - b_deg;
  if (d > 180) d -= 360;
  if (d < -180) d += 360;
  return std::abs(d);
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

namespace {
// The states' memory of the last problem this thread solved, kept for the next: replanning
// every cycle then costs no fresh pages.
thread_local std::vector<PlanningProblem::State, LargePageAllocator<PlanningProblem::State>> spare_states;
}  // namespace

double segmentDistance(const PlanPoint& a, const PlanPoint& b, const PlanPoint& p) {
  const double vx = b.x_m - a.x_m, vy = b.y_m - a.y_m, length2 = vx * vx + vy * vy;
  const double t = length2 > 0 ? std::clamp(((p.x_m - a.x_m) * vx + (p.y_m - a.y_m) * vy) / length2, 0.0, 1.0) : 0.0;
  return distance(a.x_m + t * vx, a.y_m + t * vy, p.x_m, p.y_m);
}

double pathClearance(const std::vector<PlanPose>& path, const std::vector<PlanPoint>& obstacles) {
  double nearest = INFINITY;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const PlanPoint a{path[i].x_m, path[i].y_m}, b = i + 1 < path.size() ? PlanPoint{path[i + 1].x_m, path[i + 1].y_m} : a;
    for (const PlanPoint& o : obstacles) nearest = std::min(nearest, segmentDistance(a, b, o));
  }
  return nearest;
}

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
  // Per sector of headings phi (from the bearing), the most any walk gains towards the goal:
  // v cos(phi + its direction), at its largest over the sector.
  slowness_s_m_.assign(kSectors, INFINITY);
  for (int k = 0; k < kSectors; ++k) {
    const double lo = -180 + k * kSector_deg, hi = lo + kSector_deg;
    double gain = 0;
    for (const PlanAction& a : domain.actions) {
      const double d = std::hypot(a.dx_m, a.dy_m);
      if (d <= 0 || a.dtheta_deg != 0) continue;
      const double direction = std::atan2(a.dy_m, a.dx_m) * 180 / kPi;
      // The walk heads straight at the goal when phi = -direction; otherwise the sector's
      // nearest edge is its best.
      const double best = -direction, from_lo = normalizeHeading(best - lo);
      const double off = from_lo >= 0 && from_lo <= kSector_deg
                             ? 0.0
                             : std::min(headingDifference(best, lo), headingDifference(best, hi));
      gain = std::max(gain, d / a.time_s * std::cos(off * kPi / 180));
    }
    if (gain > 0) slowness_s_m_[std::size_t(k)] = 1 / gain;
  }
  for (int k = 0; k < kSectors; ++k)
    if (std::isfinite(slowness_s_m_[std::size_t(k)])) sectors_by_speed_.push_back(k);
  std::stable_sort(sectors_by_speed_.begin(), sectors_by_speed_.end(),
                   [&](int a, int b) { return slowness_s_m_[std::size_t(a)] < slowness_s_m_[std::size_t(b)]; });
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
  switch_cost_ = normalizedCost(spec.switch_cost_s, reference_time_s_);
  position_tolerance_m_ = std::max(spec.position_tolerance_m, spec.adaptive_fraction * start_distance_m_);
  if (spec_.key_position_m <= 0) spec_.key_position_m = position_tolerance_m_ / 2;
  if (spec_.key_orientation_deg <= 0) spec_.key_orientation_deg = spec.orientation_tolerance_deg / 2;
  states_.swap(spare_states);
  states_.clear();
  states_.reserve(1 << 12);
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
    allowed_class_.push_back(it - classes.begin());
  }
  if (spec.lattice_table && spec.heuristic == PlanHeuristic::Time && !spec.ball_goal) {
    // Tolerances rounded up, so that adaptive ones share tables: a wider goal only lowers the
    // table's costs, so it stays a lower bound.
    const auto up = [](double v, double step) { return std::ceil(v / step - 1e-9) * step; };
    LatticeTableSpec t;
    t.domain = &domain;
    t.position_tolerance_m = up(position_tolerance_m_, 0.025);
    t.orientation_tolerance_deg = up(spec.orientation_tolerance_deg, 1.0);
    goal_cos_ = std::cos(spec.goal.theta_deg * kPi / 180), goal_sin_ = std::sin(spec.goal.theta_deg * kPi / 180);
    const double bx = spec.ball.x_m - spec.goal.x_m, by = spec.ball.y_m - spec.goal.y_m;
    t.ball_x_m = bx * goal_cos_ + by * goal_sin_, t.ball_y_m = -bx * goal_sin_ + by * goal_cos_;
    t.switch_cost_s = spec.switch_cost_s;
    t.phi_deg = normalizeHeading(spec.start.theta_deg - spec.goal.theta_deg);
    lattice_ = LatticeTable::get(t);
  }
}

PlanningProblem::~PlanningProblem() {
  states_.clear();
  if (states_.capacity() > spare_states.capacity()) spare_states.swap(states_);
}

StateId PlanningProblem::initial() {
  // A search that restarts (anytime A*) calls this again and may keep states of its earlier
  // runs: they stay valid, and the start is always state 0.
  if (!states_.empty()) return 0;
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
    if (!keepsClear({s.agent.x_m, s.agent.y_m}, {next.agent.x_m, next.agent.y_m})) continue;
    const bool switches = s.last_action >= 0 && static_cast<std::size_t>(s.last_action) != k;
    const double cost = normalizedCost(a.time_s + (switches ? spec_.switch_cost_s : 0.0), reference_time_s_) +
                        spec_.obstacle_weight *
                            obstaclesPenalty({next.agent.x_m, next.agent.y_m}, spec_.obstacles, spec_.obstacle_radius_m);
    next.g = s.g + cost;
    // With a switch cost the key keeps the last action, so one pose is searched once per last
    // action. But a state whose g is at least the switch cost above another's at the same pose,
    // with the same actions allowed next, can do nothing the other cannot do as cheaply (any
    // first action costs the other at most one switch more, and after it they are alike): it
    // is not made at all. With exact state identity that loses no plan (tested).
    if (spec_.switch_cost_s > 0 && spec_.prune_dominated) {
      const auto [least, fresh] = least_g_.try_emplace(dominanceKey(next), next.g);
      if (!fresh) {
        if (next.g >= least->second + switch_cost_ - 1e-12) continue;
        least->second = std::min(least->second, next.g);
      }
    }
    states_.push_back(next);
    out.push_back({static_cast<StateId>(states_.size() - 1), static_cast<ActionId>(k), cost});
  }
}

bool PlanningProblem::keepsClear(const PlanPoint& from, const PlanPoint& to) const {
  if (spec_.obstacle_clearance_m <= 0) return true;
  for (const PlanPoint& o : spec_.obstacles) {
    const double now = distance(from.x_m, from.y_m, o.x_m, o.y_m);
    // Never nearer than the clearance; from inside it, never nearer than now (only away).
    if (segmentDistance(from, to, o) < std::min(spec_.obstacle_clearance_m, now) - 1e-12) return false;
  }
  return true;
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
  double time_s = combined_moves_ ? std::max(walk_s, turn_s) : walk_s + turn_s;
  if (!combined_moves_ && !spec_.ball_goal && d > 0 && fastest_turn_deg_s_ > 0)
    time_s = std::max(time_s, walkAndTurnTime_s(s, d));
  double h = normalizedCost(time_s, reference_time_s_);
  if (lattice_) h = std::max(h, normalizedCost(latticeBound_s(s), reference_time_s_));
  return h;
}

// Near the goal, the table; further, the least over the regions where a plan first comes
// near of walking there at the fastest speed, turning to some heading and the table's cost from
// the region with it (plan_lattice_table.hpp).
double PlanningProblem::latticeBound_s(const State& s) const {
  const double dx = s.agent.x_m - spec_.goal.x_m, dy = s.agent.y_m - spec_.goal.y_m;
  const double x = dx * goal_cos_ + dy * goal_sin_, y = -dx * goal_sin_ + dy * goal_cos_;
  const int m = lattice_->headingIndex(s.agent.theta_deg - spec_.goal.theta_deg);
  double bound = lattice_->cost_s(x, y, m, lattice_->actionClass(s.last_action));
  if (!std::isfinite(bound) || bound < 0) bound = 0;  // outside the table, or no way found in it
  if (x * x + y * y > lattice_->entryRadius_m() * lattice_->entryRadius_m()) {
    // In floats, a region at a time into an array, then the least: the loop vectorizes (the
    // regions' radii are rounded up and the result taken a hundred-thousandth lower, so that
    // float rounding never lifts the bound).
    const std::size_t n = lattice_->entryX().size();
    const float* rx = lattice_->entryX().data();
    const float* ry = lattice_->entryY().data();
    const float* rr = lattice_->entryRadius().data();
    const float* costs = lattice_->entryCosts(m, lattice_->actionClass(s.last_action));
    const float fx = static_cast<float>(x), fy = static_cast<float>(y), slowness = static_cast<float>(1 / lattice_->fastest_m_s());
    float values[256];
    double least = INFINITY;
    for (std::size_t start = 0; start < n; start += 256) {
      const std::size_t count = std::min<std::size_t>(256, n - start);
      for (std::size_t g = 0; g < count; ++g) {
        const float ex = fx - rx[start + g], ey = fy - ry[start + g];
        const float walk = std::max(0.0f, std::sqrt(ex * ex + ey * ey) - rr[start + g]) * slowness;
        values[g] = walk + costs[start + g];
      }
      for (std::size_t g = 0; g < count; ++g) least = std::min(least, static_cast<double>(values[g]));
    }
    least *= 1 - 1e-5;
    if (std::isfinite(least)) bound = std::max(bound, least);
  }
  return bound;
}

// A plan walks with headings that bring it nearer the goal at some rate, and it must turn from
// its heading to them and from them to the goal's. Take the heading phi of its walks that nears
// the goal fastest: the plan turns at least from the heading to phi and on to the goal's (less
// the tolerance), and walks at most at phi's rate. The least of that over all phi (sector by
// sector, each at its most favourable) never exceeds the plan's time.
double PlanningProblem::walkAndTurnTime_s(const State& s, double distance_m) const {
  const double bearing = std::atan2(spec_.goal.y_m - s.agent.y_m, spec_.goal.x_m - s.agent.x_m) * 180 / kPi;
  const double heading = normalizeHeading(s.agent.theta_deg - bearing);
  const double goal_heading = normalizeHeading(spec_.goal.theta_deg - bearing);
  const double half = kSector_deg / 2, tolerance = spec_.orientation_tolerance_deg;
  double least = INFINITY;
  // Fastest sectors first: once a sector's walk alone takes as long as the least so far, no
  // slower one (its turns cost >= 0) can be less, so the rest are skipped; the least is the same.
  for (const int k : sectors_by_speed_) {
    const double slowness = slowness_s_m_[std::size_t(k)];
    if (distance_m * slowness >= least) break;
    const double centre = -180 + (k + 0.5) * kSector_deg;
    const double turn = std::max(0.0, nearHeadingDifference(heading, centre) - half) +
                        std::max(0.0, nearHeadingDifference(centre, goal_heading) - tolerance - half);
    least = std::min(least, turn / fastest_turn_deg_s_ + distance_m * slowness);
  }
  return std::isfinite(least) ? least : 0.0;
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

// The state's cells at the key's resolution (pose and ball), and a class of last actions.
std::uint64_t PlanningProblem::cellKey(const State& s, std::int64_t last_class) const {
  auto cell = [](double v, double size) { return static_cast<std::int64_t>(std::floor(v / size)); };
  std::uint64_t h = 1469598103934665603ULL;
  for (const std::int64_t v : {cell(s.agent.x_m, spec_.key_position_m), cell(s.agent.y_m, spec_.key_position_m),
                               cell(s.agent.theta_deg + 180, spec_.key_orientation_deg),
                               cell(s.ball.x_m, spec_.key_position_m), cell(s.ball.y_m, spec_.key_position_m), last_class}) {
    h ^= static_cast<std::uint64_t>(v) + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
    h *= 1099511628211ULL;
  }
  return h;
}

std::uint64_t PlanningProblem::dominanceKey(const State& s) const {
  return cellKey(s, allowed_class_[std::size_t(s.last_action + 1)]);
}

std::uint64_t PlanningProblem::key(StateId id) {
  const State& s = states_[id];
  return cellKey(s, follow_class_[std::size_t(s.last_action + 1)]);
}

}  // namespace skillforge::kernel
