// Whether obstacles whose clearances overlap ring the goal off from the start, so that no path
// (let alone a plan of the lattice) can reach it: a search would otherwise expand states until
// its limit and answer "raise the limit". The answer errs one way only: true means certainly
// enclosed; false means maybe reachable, for the search to find out.
#pragma once

#include <vector>

#include "planning/planning_problem.hpp"

namespace skillforge::kernel {

struct Enclosure {
  bool enclosed = false;
  std::vector<std::size_t> ring;  // the obstacles (indices) of the cluster that encloses
};

// `goal_tolerance_m`: the goal counts as reached anywhere within it. A start within the
// clearance of an obstacle (it may only move away) is never called enclosed.
Enclosure findEnclosure(const PlanPoint& start, const PlanPoint& goal, double goal_tolerance_m,
                        const std::vector<PlanPoint>& obstacles, double clearance_m);

}  // namespace skillforge::kernel
