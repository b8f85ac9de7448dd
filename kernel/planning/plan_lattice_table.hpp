// The obstacle-free cost-to-go of a domain's action lattice near the goal (issue #21's lattice
// heuristic), as state-lattice planners precompute it: one backward Dijkstra from the goal
// region over (cell of the goal-relative position, heading, last action's class), stored as a
// table and kept per process for every problem with the same domain, tolerances, ball offset
// and heading lattice.
//
// Why it never overestimates (the search's plans stay the cheapest):
// - Headings. Turns are multiples of a unit u that divides 360 (8 deg for turns of 16), so a
//   problem's headings relative to the goal's are phi + k u, phi fixed by its start. The table
//   is made for phi at the centre of a bin of width w; a real plan, rotated by at most w / 2
//   about the state it starts from, becomes a plan on the table's headings whose end is at
//   most (its extent) x w / 2 from the real end: the goal region is widened by that and by w / 2.
// - Positions. A cell is a square of c m; an action from a cell may lead to any cell its
//   image (the cell moved by the action) touches, so the table's cheapest path from a cell is
//   never dearer than any real plan from a point in it. A precondition holds in a cell when it
//   holds at some point of it (its bearing widened by what the cell and the rotation allow).
// - Leaving the table. A state outside the table's square is at least (its half-width - the
//   goal's tolerance) from the goal: the fastest walk needs that long, which is what an action
//   leading out of the square costs beyond its own time.
// - Obstacles, their penalties and the clearance only add cost, so leaving them out is a bound.
// - Costs are counted in ticks of 5 ms, each action's rounded down, and read a millionth lower.
// Beyond the square (PlanningProblem::latticeBound_s): a plan from there first comes within the
// entry radius by a walk, at a cell of one of the entry regions; before it walks at least the
// distance at the fastest walk, and its actions cost at least their excess over that (turns, a
// Front that a turn or FrontF needs), from its heading and class to those it enters with.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "planning/planning_domain.hpp"

namespace skillforge::kernel {

struct LatticeTableSpec {
  const PlanningDomain* domain = nullptr;
  double position_tolerance_m = 0.2, orientation_tolerance_deg = 15;
  double ball_x_m = 0.5, ball_y_m = 0;  // the ball in the goal's frame (x along the goal's heading)
  double switch_cost_s = 0;
  double phi_deg = 0;  // the problem's heading offset: its headings are goal + phi + k unit
};

class LatticeTable {
 public:
  // The table for `spec`, made once per process for each different spec (thread-safe);
  // null when the domain is no lattice (a walk that turns, turns not multiples of a unit
  // dividing 360, the ball moved by an action).
  static std::shared_ptr<const LatticeTable> get(const LatticeTableSpec& spec);
  // The heading unit of the domain's turns (degrees), or 0 if it has none a table can use.
  static double headingUnit(const PlanningDomain& domain);

  int headings() const { return headings_; }
  int headingIndex(double relative_heading_deg) const;  // of a state's heading minus the goal's
  int actionClass(int last_action) const { return class_of_last_[std::size_t(last_action + 1)]; }
  // Seconds at least from a goal-relative position, heading index and class; < 0 outside.
  double cost_s(double x_m, double y_m, int heading, int cls) const;
  double halfWidth_m() const { return half_width_m_; }

  // Where a plan from outside first comes within `entry_radius_m` of the goal: regions of
  // cells, each a centre and a radius holding its cells.
  struct Region {
    double x_m, y_m, radius_m;
  };
  const std::vector<Region>& entry() const { return entry_; }
  // The same, as arrays of floats the heuristic's loop can vectorize.
  const std::vector<float>& entryX() const { return entry_x_; }
  const std::vector<float>& entryY() const { return entry_y_; }
  const std::vector<float>& entryRadius() const { return entry_r_; }
  // Per region, for a state outside with this heading index and class: the least of what its
  // actions cost beyond their distance at the fastest walk until it enters the region, plus
  // the table's cost from there. The regions of one (heading, class) are contiguous.
  const float* entryCosts(int heading, int cls) const {
    return entry_cost_.data() + (std::size_t(heading) * classes_ + cls) * entry_.size();
  }
  double entryRadius_m() const { return entry_radius_m_; }
  std::size_t nodes() const { return cost_.size(); }
  double fastest_m_s() const { return fastest_m_s_; }

  struct Build;  // the construction (plan_lattice_table.cpp)

 private:
  double unit_deg_ = 8, bin_centre_deg_ = 0, cell_m_ = 0.025, half_width_m_ = 0.6, entry_radius_m_ = 0.6;
  double fastest_m_s_ = 1;
  int headings_ = 45, classes_ = 1, cells_ = 48;
  std::vector<int> class_of_last_;  // by last action + 1
  std::vector<std::uint16_t> cost_;  // ticks of 5 ms, [((cell_y * cells + cell_x) * headings + heading) * classes + class]
  std::vector<Region> entry_;
  std::vector<float> entry_x_, entry_y_, entry_r_;
  std::vector<float> entry_cost_;  // [(heading * classes + class) * regions + region]
};

}  // namespace skillforge::kernel
