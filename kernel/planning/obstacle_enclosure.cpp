#include "planning/obstacle_enclosure.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace skillforge::kernel {
namespace {

double distance(const PlanPoint& a, const PlanPoint& b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

std::size_t root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Whether the free space around one cluster of overlapping clearance discs keeps the goal from
// the start, on a grid that can only overstate the free space: a cell counts as blocked when one
// disc covers all of it, and free cells join their eight neighbours. A path of the plane passes
// through free cells, each next to the one before, so where the grid finds no way, there is none.
// Only one cluster at a time: disjoint closed sets that each leave two points connected leave
// them connected together (Janiszewski's theorem), so one cluster must do the enclosing.
bool clusterEncloses(const PlanPoint& start, const PlanPoint& goal, double tolerance_m,
                     const std::vector<PlanPoint>& discs, double radius_m) {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const PlanPoint& d : discs) {
    x0 = std::min(x0, d.x_m - radius_m), x1 = std::max(x1, d.x_m + radius_m);
    y0 = std::min(y0, d.y_m - radius_m), y1 = std::max(y1, d.y_m + radius_m);
  }
  // About a centimetre a cell, coarser for a cluster so wide that it would pass a million cells.
  const double cell = std::max(0.01, std::sqrt((x1 - x0) * (y1 - y0) / 1e6));
  x0 -= 2 * cell, y0 -= 2 * cell, x1 += 2 * cell, y1 += 2 * cell;  // a free border all around
  const auto inside = [&](const PlanPoint& p, double margin) {
    return p.x_m - margin > x0 && p.x_m + margin < x1 && p.y_m - margin > y0 && p.y_m + margin < y1;
  };
  const bool start_inside = inside(start, 0), goal_inside = inside(goal, tolerance_m);
  if (!start_inside && !goal_inside) return false;  // both reach the free space outside the box
  const int nx = static_cast<int>(std::ceil((x1 - x0) / cell)), ny = static_cast<int>(std::ceil((y1 - y0) / cell));
  const double half_diagonal = cell * std::sqrt(0.5);
  // A disc covers a cell when the cell's centre is nearer it than its radius less the half
  // diagonal (compared squared: no square root per cell and disc).
  const double cover = std::max(0.0, radius_m - half_diagonal), cover2 = cover * cover;
  const auto centre = [&](int i, int j) { return PlanPoint{x0 + (i + 0.5) * cell, y0 + (j + 0.5) * cell}; };
  std::vector<char> state(std::size_t(nx) * std::size_t(ny), 0);  // 0 free, 1 blocked, 2 reached
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const PlanPoint c = centre(i, j);
      for (const PlanPoint& d : discs)
        if ((c.x_m - d.x_m) * (c.x_m - d.x_m) + (c.y_m - d.y_m) * (c.y_m - d.y_m) < cover2) {
          state[std::size_t(j) * nx + i] = 1;
          break;
        }
    }
  std::vector<std::pair<int, int>> todo;
  const auto reach = [&](int i, int j) {
    char& s = state[std::size_t(j) * nx + i];
    if (s == 0) s = 2, todo.emplace_back(i, j);
  };
  if (start_inside) {
    reach(std::clamp(int((start.x_m - x0) / cell), 0, nx - 1), std::clamp(int((start.y_m - y0) / cell), 0, ny - 1));
  } else {
    for (int i = 0; i < nx; ++i) reach(i, 0), reach(i, ny - 1);
    for (int j = 0; j < ny; ++j) reach(0, j), reach(nx - 1, j);
  }
  bool reached_border = !start_inside;
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (distance(centre(i, j), goal) <= tolerance_m + half_diagonal) return false;
    if (i == 0 || j == 0 || i == nx - 1 || j == ny - 1) reached_border = true;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if ((di || dj) && i + di >= 0 && i + di < nx && j + dj >= 0 && j + dj < ny) reach(i + di, j + dj);
  }
  return !(reached_border && !goal_inside);
}

}  // namespace

Enclosure findEnclosure(const PlanPoint& start, const PlanPoint& goal, double goal_tolerance_m,
                        const std::vector<PlanPoint>& obstacles, double clearance_m) {
  Enclosure out;
  if (clearance_m <= 0 || obstacles.size() < 3) return out;  // two discs leave no hole
  for (const PlanPoint& o : obstacles)
    if (distance(start, o) < clearance_m) return out;
  std::vector<std::size_t> parent(obstacles.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t a = 0; a < obstacles.size(); ++a)
    for (std::size_t b = a + 1; b < obstacles.size(); ++b)
      if (distance(obstacles[a], obstacles[b]) < 2 * clearance_m) parent[root(parent, a)] = root(parent, b);
  for (std::size_t r = 0; r < obstacles.size(); ++r) {
    if (root(parent, r) != r) continue;
    std::vector<std::size_t> members;
    std::vector<PlanPoint> discs;
    for (std::size_t i = 0; i < obstacles.size(); ++i)
      if (root(parent, i) == r) members.push_back(i), discs.push_back(obstacles[i]);
    if (discs.size() >= 3 && clusterEncloses(start, goal, goal_tolerance_m, discs, clearance_m)) {
      out.enclosed = true;
      out.ring = members;
      return out;
    }
  }
  return out;
}

}  // namespace skillforge::kernel
