#include "planning/plan_lattice_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <queue>
#include <string>

namespace skillforge::kernel {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHasBallDistance_m = 0.3, kHasBallBearing_deg = 30, kAlignedBearing_deg = 10;  // as the problem's
constexpr double kBin_deg = 1.0;    // the width of a table's bin of heading offsets
constexpr double kCell_m = 0.025;   // the cells' side
constexpr double kReach_m = 1.2;    // the table's square reaches this beyond the goal's tolerance
// Plans from outside are followed from where they first come within this of the tolerance:
// well inside the square, where leaving it again is dear (its bound is only the walk back).
constexpr double kEntry_m = 0.7;
constexpr int kSectors = 32, kDepths = 2;  // the entry regions: sectors around the goal x depths
constexpr double kBallRounding_m = 1e-4;  // the ball's offset, rounded to this for the key
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kTick_s = 0.005;                // the table's unit of cost
constexpr std::uint16_t kUnreached = UINT16_MAX;  // no way to the goal found

double normalize(double deg) {
  deg = std::fmod(deg, 360.0);
  if (deg > 180) deg -= 360;
  if (deg <= -180) deg += 360;
  return deg;
}

bool hasPrecondition(const PlanAction& a, Precondition p) {
  return std::find(a.preconditions.begin(), a.preconditions.end(), p) != a.preconditions.end();
}

}  // namespace

double LatticeTable::headingUnit(const PlanningDomain& domain) {
  long unit = 360000;  // millidegrees
  for (const PlanAction& a : domain.actions) {
    if (a.ball_dx_m != 0 || a.ball_dy_m != 0) return 0;                   // the ball moves: no fixed offset
    if (a.dtheta_deg != 0 && (a.dx_m != 0 || a.dy_m != 0)) return 0;      // a walk that turns: no lattice
    const double milli = std::abs(a.dtheta_deg) * 1000;
    if (std::abs(milli - std::round(milli)) > 1e-6) return 0;
    unit = std::gcd(unit, static_cast<long>(std::round(milli)));
  }
  const double deg = unit / 1000.0;
  return 360.0 / deg <= 90 ? deg : 0;  // more headings than that: too big a table
}

struct LatticeTable::Build {
  static std::shared_ptr<const LatticeTable> make(const LatticeTableSpec& s, double unit);
};

int LatticeTable::headingIndex(double relative_deg) const {
  double k = std::round((normalize(relative_deg) - bin_centre_deg_) / unit_deg_);
  int m = static_cast<int>(k) % headings_;
  return m < 0 ? m + headings_ : m;
}

double LatticeTable::cost_s(double x_m, double y_m, int heading, int cls) const {
  const int i = static_cast<int>(std::floor((x_m + half_width_m_) / cell_m_));
  const int j = static_cast<int>(std::floor((y_m + half_width_m_) / cell_m_));
  if (i < 0 || j < 0 || i >= cells_ || j >= cells_) return -1;
  const std::uint16_t ticks = cost_[((std::size_t(j) * cells_ + i) * headings_ + heading) * classes_ + cls];
  // A millionth lower: rounding never lifts a cost above the truth.
  return ticks == kUnreached ? INFINITY : ticks * kTick_s * (1 - 1e-6);
}

std::shared_ptr<const LatticeTable> LatticeTable::Build::make(const LatticeTableSpec& s, double unit) {
  auto table = std::make_shared<LatticeTable>();
  LatticeTable& t = *table;
  const PlanningDomain& domain = *s.domain;
  const std::size_t n_actions = domain.actions.size();
  t.unit_deg_ = unit;
  t.headings_ = static_cast<int>(std::lround(360.0 / unit));
  const double bin = std::min(kBin_deg, unit);
  t.bin_centre_deg_ = (std::floor(std::fmod(std::fmod(s.phi_deg, unit) + unit, unit) / bin) + 0.5) * bin;
  t.cell_m_ = kCell_m;
  t.half_width_m_ = s.position_tolerance_m + kReach_m;
  t.cells_ = static_cast<int>(std::ceil(2 * t.half_width_m_ / kCell_m));
  t.half_width_m_ = t.cells_ * kCell_m / 2;
  t.entry_radius_m_ = s.position_tolerance_m + kEntry_m;
  const int H = t.headings_, N = t.cells_;
  const double c = t.cell_m_, x0 = -t.half_width_m_;

  // Classes of last actions, as the problem keys them: what may follow (with a switch cost,
  // the last action itself).
  std::vector<std::vector<bool>> follows;
  for (int last = -1; last < static_cast<int>(n_actions); ++last) {
    std::vector<bool> f;
    for (const PlanAction& a : domain.actions)
      f.push_back(a.previous.empty() ||
                  (last >= 0 && std::find(a.previous.begin(), a.previous.end(), std::size_t(last)) != a.previous.end()));
    int cls = static_cast<int>(std::find(follows.begin(), follows.end(), f) - follows.begin());
    if (s.switch_cost_s > 0 || cls == static_cast<int>(follows.size())) cls = static_cast<int>(follows.size()), follows.push_back(f);
    t.class_of_last_.push_back(cls);
  }
  const int K = t.classes_ = static_cast<int>(follows.size());
  std::vector<int> last_of_class(K, -2);  // with a switch cost each class is one last action
  for (int last = -1; last < static_cast<int>(n_actions); ++last) last_of_class[t.class_of_last_[last + 1]] = last;

  // The widening for the heading bin: a rotation by half the bin about any state of the table.
  const double half_bin_rad = bin / 2 * kPi / 180;
  // (Any two points of the square are at most 2 sqrt(2) half-widths apart.)
  const double spread = (s.position_tolerance_m + 2 * std::sqrt(2.0) * t.half_width_m_) * half_bin_rad;
  const double goal_radius = s.position_tolerance_m + spread;
  const double goal_turn = s.orientation_tolerance_deg + bin / 2;
  double fastest = 0, longest = 0;
  for (const PlanAction& a : domain.actions) {
    const double d = std::hypot(a.dx_m, a.dy_m);
    if (d > 0) fastest = std::max(fastest, d / a.time_s), longest = std::max(longest, d);
  }
  const auto heading = [&](int m) { return normalize(t.bin_centre_deg_ + m * unit); };

  // Preconditions per cell and heading: met at some point of the cell (and of the rotation).
  // (+ the rounding of the ball's offset in get(), so that problems that differ by it share.)
  const double cell_reach = c / std::sqrt(2.0) + spread + kBallRounding_m;
  std::vector<char> aligned(std::size_t(N) * N * H), has_ball(std::size_t(N) * N * H);
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      const double x = x0 + (i + 0.5) * c, y = x0 + (j + 0.5) * c;
      const double r = std::hypot(s.ball_x_m - x, s.ball_y_m - y);
      const double bearing = std::atan2(s.ball_y_m - y, s.ball_x_m - x) * 180 / kPi;
      const double slack = r <= cell_reach ? 180.0 : std::asin(cell_reach / r) * 180 / kPi + bin / 2;
      for (int m = 0; m < H; ++m) {
        const double off = std::abs(normalize(bearing - heading(m)));
        const std::size_t id = (std::size_t(j) * N + i) * H + m;
        aligned[id] = off <= kAlignedBearing_deg + slack;
        has_ball[id] = r <= kHasBallDistance_m + cell_reach && off <= kHasBallBearing_deg + slack;
      }
    }
  const auto allowed = [&](std::size_t cell_heading, const PlanAction& a) {
    return (!hasPrecondition(a, Precondition::AlignedWBall) || aligned[cell_heading]) &&
           (!hasPrecondition(a, Precondition::HasTheBall) || has_ball[cell_heading]);
  };
  const auto steps = [&](const PlanAction& a) { return static_cast<int>(std::lround(a.dtheta_deg / unit)); };
  const auto step_cost = [&](int cls, std::size_t a) {
    const int last = last_of_class[cls];
    const bool switches = s.switch_cost_s > 0 && last >= 0 && last != static_cast<int>(a);
    return domain.actions[a].time_s + (switches ? s.switch_cost_s : 0.0);
  };

  // Dijkstra backward. Sources: the goal's nodes (0), and every node with an action leading
  // (partly) out of the square, at that action's cost + the least walk back from outside.
  if (!(fastest > 0)) return nullptr;  // nothing walks: nothing to tabulate
  t.fastest_m_s_ = fastest;
  const double outside = std::max(0.0, t.half_width_m_ - goal_radius) / fastest;
  // Costs in ticks, each action's rounded down (still a lower bound), so that the queue is an
  // array of buckets (Dial's algorithm): the table of a domain takes a tenth of a second.
  const auto ticks = [](double seconds) { return static_cast<std::uint32_t>(std::floor(seconds / kTick_s + 1e-9)); };
  std::vector<std::uint32_t> step_ticks(std::size_t(K) * n_actions);
  for (int k = 0; k < K; ++k)
    for (std::size_t a = 0; a < n_actions; ++a) step_ticks[std::size_t(k) * n_actions + a] = ticks(step_cost(k, a));
  const std::uint32_t outside_ticks = ticks(outside);
  // Per heading and action: the displacement, and the cells (relative) whose image touches a cell.
  struct Move {
    double vx, vy;
    int di_lo, di_hi, dj_lo, dj_hi;
  };
  std::vector<Move> moves(std::size_t(H) * n_actions);
  for (int m = 0; m < H; ++m)
    for (std::size_t a = 0; a < n_actions; ++a) {
      const PlanAction& act = domain.actions[a];
      const double hd = heading(m) * kPi / 180;
      Move& mv = moves[std::size_t(m) * n_actions + a];
      mv.vx = act.dx_m * std::cos(hd) - act.dy_m * std::sin(hd), mv.vy = act.dx_m * std::sin(hd) + act.dy_m * std::cos(hd);
      // A turn stays in its cell; a walk's image may touch two cells a side (widened by a
      // rounding's worth, so that touching counts).
      const bool walks = act.dx_m != 0 || act.dy_m != 0;
      mv.di_lo = walks ? static_cast<int>(std::floor(-mv.vx / c - 1e-9)) : 0;
      mv.di_hi = walks ? static_cast<int>(std::ceil(1 - mv.vx / c + 1e-9)) - 1 : 0;
      mv.dj_lo = walks ? static_cast<int>(std::floor(-mv.vy / c - 1e-9)) : 0;
      mv.dj_hi = walks ? static_cast<int>(std::ceil(1 - mv.vy / c + 1e-9)) - 1 : 0;
    }
  std::vector<std::uint32_t> best(std::size_t(N) * N * H * K, UINT32_MAX);
  std::vector<std::vector<std::uint32_t>> buckets;
  const auto node = [&](int i, int j, int m, int k) { return ((std::size_t(j) * N + i) * H + m) * K + k; };
  const auto offer = [&](std::size_t id, std::uint32_t value) {
    if (value >= best[id]) return;
    best[id] = value;
    if (value >= buckets.size()) buckets.resize(value + 1);
    buckets[value].push_back(static_cast<std::uint32_t>(id));
  };
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      const double lo_x = x0 + i * c, lo_y = x0 + j * c;
      const double near_x = std::max({lo_x, -lo_x - c, 0.0}), near_y = std::max({lo_y, -lo_y - c, 0.0});
      const bool goal_cell = std::hypot(near_x, near_y) <= goal_radius;
      for (int m = 0; m < H; ++m) {
        const std::size_t ch = (std::size_t(j) * N + i) * H + m;
        for (int k = 0; k < K; ++k) {
          if (goal_cell && std::abs(heading(m)) <= goal_turn) offer(node(i, j, m, k), 0);
          for (std::size_t a = 0; a < n_actions; ++a) {
            const Move& mv = moves[std::size_t(m) * n_actions + a];
            if (!follows[k][a] || !allowed(ch, domain.actions[a])) continue;
            if (lo_x + mv.vx < x0 || lo_y + mv.vy < x0 || lo_x + c + mv.vx > -x0 || lo_y + c + mv.vy > -x0)
              offer(node(i, j, m, k), step_ticks[std::size_t(k) * n_actions + a] + outside_ticks);
          }
        }
      }
    }
  // Per class reached: the actions that lead to it.
  std::vector<std::vector<std::size_t>> into(K);
  for (std::size_t a = 0; a < n_actions; ++a) into[t.class_of_last_[a + 1]].push_back(a);
  for (std::uint32_t value = 0; value < buckets.size(); ++value)
    for (std::size_t next = 0; next < buckets[value].size(); ++next) {
      const std::uint32_t id = buckets[value][next];
      if (best[id] != value) continue;  // reached more cheaply since
      const int k2 = static_cast<int>(id % K), m2 = static_cast<int>(id / K % H);
      const int cell = static_cast<int>(id / K / H), i2 = cell % N, j2 = cell / N;
      for (const std::size_t a : into[k2]) {
        const PlanAction& act = domain.actions[a];
        const int m = ((m2 - steps(act)) % H + H) % H;
        const Move& mv = moves[std::size_t(m) * n_actions + a];
        const bool conditional = !act.preconditions.empty();
        for (int j = std::max(0, j2 + mv.dj_lo); j <= std::min(N - 1, j2 + mv.dj_hi); ++j)
          for (int i = std::max(0, i2 + mv.di_lo); i <= std::min(N - 1, i2 + mv.di_hi); ++i) {
            if (conditional && !allowed((std::size_t(j) * N + i) * H + m, act)) continue;
            for (int k = 0; k < K; ++k)
              if (follows[k][a]) offer(node(i, j, m, k), value + step_ticks[std::size_t(k) * n_actions + a]);
          }
      }
    }
  // Stored as ticks in 16 bits (a table of domain II is 5 MB): a cost beyond the largest is
  // kept as the largest, which stays a lower bound.
  t.cost_.assign(best.size(), kUnreached);
  for (std::size_t id = 0; id < best.size(); ++id)
    if (best[id] != UINT32_MAX) t.cost_[id] = static_cast<std::uint16_t>(std::min<std::uint32_t>(best[id], kUnreached - 1));
  const auto cost_of = [&](std::size_t id) {
    return t.cost_[id] == kUnreached ? kInf : static_cast<float>(t.cost_[id] * kTick_s * (1 - 1e-6));
  };

  // The entry regions: cells touching the ring a plan from outside first lands in.
  const double inner = t.entry_radius_m_ - longest;
  std::vector<std::vector<std::pair<int, int>>> members(kSectors * kDepths);
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      const double lo_x = x0 + i * c, lo_y = x0 + j * c;
      const double near = std::hypot(std::max({lo_x, -lo_x - c, 0.0}), std::max({lo_y, -lo_y - c, 0.0}));
      const double far = std::hypot(std::max(std::abs(lo_x), std::abs(lo_x + c)), std::max(std::abs(lo_y), std::abs(lo_y + c)));
      if (near > t.entry_radius_m_ || far <= inner) continue;
      const double x = lo_x + c / 2, y = lo_y + c / 2, r = std::hypot(x, y);
      const int sector = std::min(kSectors - 1, static_cast<int>((std::atan2(y, x) + kPi) / (2 * kPi) * kSectors));
      const int depth = std::clamp(static_cast<int>((r - inner) / (longest / kDepths)), 0, kDepths - 1);
      members[std::size_t(sector * kDepths + depth)].push_back({i, j});
    }
  // Per region: where it is, and its least table cost per heading and class entered with.
  std::vector<std::vector<float>> entered;
  for (const auto& cells : members) {
    if (cells.empty()) continue;
    Region g{0, 0, 0};
    for (const auto& [i, j] : cells) g.x_m += x0 + (i + 0.5) * c, g.y_m += x0 + (j + 0.5) * c;
    g.x_m /= double(cells.size()), g.y_m /= double(cells.size());
    std::vector<float> least(std::size_t(H) * K, kInf);
    for (const auto& [i, j] : cells) {
      g.radius_m = std::max(g.radius_m, std::hypot(x0 + (i + 0.5) * c - g.x_m, x0 + (j + 0.5) * c - g.y_m) + c / std::sqrt(2.0));
      for (int m = 0; m < H; ++m)
        for (int k = 0; k < K; ++k) least[std::size_t(m) * K + k] = std::min(least[std::size_t(m) * K + k], cost_of(node(i, j, m, k)));
    }
    // (The radius rounded up and the centre kept, so that floats never shorten the walk.)
    g.radius_m += 1e-5;
    t.entry_.push_back(g);
    t.entry_x_.push_back(static_cast<float>(g.x_m)), t.entry_y_.push_back(static_cast<float>(g.y_m));
    t.entry_r_.push_back(static_cast<float>(g.radius_m));
    entered.push_back(std::move(least));
  }
  // Before it enters a region a plan walks there (at least the distance at the fastest walk)
  // and may turn and change class on the way: what its actions cost beyond their distance at
  // the fastest walk, from each heading and class to the ones it enters with (preconditions
  // left out), by a Dijkstra backward over (heading, class) from each region's least costs.
  std::vector<double> excess(std::size_t(K) * n_actions);
  for (int k = 0; k < K; ++k)
    for (std::size_t a = 0; a < n_actions; ++a) {
      const PlanAction& act = domain.actions[a];
      excess[std::size_t(k) * n_actions + a] = std::max(0.0, step_cost(k, a) - std::hypot(act.dx_m, act.dy_m) / fastest);
    }
  const std::size_t regions = t.entry_.size(), states = std::size_t(H) * K;
  std::vector<bool> entered_by_walk(std::size_t(K), false);
  for (std::size_t a = 0; a < n_actions; ++a)
    if (domain.actions[a].dx_m != 0 || domain.actions[a].dy_m != 0) entered_by_walk[std::size_t(t.class_of_last_[a + 1])] = true;
  t.entry_cost_.assign(states * regions, kInf);
  std::vector<double> d(states);
  for (std::size_t g = 0; g < regions; ++g) {
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (std::size_t v = 0; v < states; ++v) {
      // A plan enters by a walk (a turn does not move it): the class it enters with is a walk's.
      d[v] = entered_by_walk[v % std::size_t(K)] ? entered[g][v] : INFINITY;
      if (std::isfinite(d[v])) queue.push({d[v], v});
    }
    while (!queue.empty()) {
      const auto [value, v] = queue.top();
      queue.pop();
      if (value > d[v]) continue;
      const int k2 = static_cast<int>(v % K), m2 = static_cast<int>(v / K);
      for (const std::size_t a : into[k2]) {
        const int m = ((m2 - steps(domain.actions[a])) % H + H) % H;
        for (int k = 0; k < K; ++k) {
          if (!follows[k][a]) continue;
          const std::size_t u = std::size_t(m) * K + k;
          const double next = value + excess[std::size_t(k) * n_actions + a];
          if (next < d[u]) d[u] = next, queue.push({next, u});
        }
      }
    }
    for (std::size_t v = 0; v < states; ++v) t.entry_cost_[v * regions + g] = static_cast<float>(d[v] * (1 - 1e-6));
  }
  return table;
}

std::shared_ptr<const LatticeTable> LatticeTable::get(const LatticeTableSpec& spec) {
  const double unit = spec.domain ? headingUnit(*spec.domain) : 0;
  if (unit <= 0) return nullptr;
  LatticeTableSpec s = spec;
  s.ball_x_m = std::round(s.ball_x_m / kBallRounding_m) * kBallRounding_m + 0.0;
  s.ball_y_m = std::round(s.ball_y_m / kBallRounding_m) * kBallRounding_m + 0.0;
  // Everything the table depends on, the domain by its content.
  std::string key;
  char buffer[256];
  for (const PlanAction& a : s.domain->actions) {
    std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g %.17g|", a.time_s, a.dx_m, a.dy_m, a.dtheta_deg);
    key += buffer;
    for (std::size_t p : a.previous) key += std::to_string(p) + ",";
    for (Precondition p : a.preconditions) key += std::to_string(static_cast<int>(p)) + ";";
    key += "/";
  }
  const double bin = std::min(kBin_deg, unit);
  const double phi_bin = std::floor(std::fmod(std::fmod(s.phi_deg, unit) + unit, unit) / bin);
  std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g %.17g %.17g %.17g", s.position_tolerance_m,
                s.orientation_tolerance_deg, s.ball_x_m, s.ball_y_m, s.switch_cost_s, phi_bin);
  key += buffer;
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const LatticeTable>> tables;
  std::lock_guard<std::mutex> lock(mutex);
  if (tables.size() >= 16 && !tables.count(key)) tables.clear();  // a bound on the memory (problems keep theirs)
  auto& slot = tables[key];
  if (!slot) slot = Build::make(s, unit);
  return slot;
}

}  // namespace skillforge::kernel
