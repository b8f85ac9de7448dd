// A plan drawn over the field, seen from above, like the thesis's figures 4.6-4.15: the
// obstacles with the radius they repel within, the start and goal poses, the ball, and the
// predicted path with the agent's heading at each step; for an executed plan, the walked path.
#pragma once

#include <string>
#include <vector>

#include "planning/plan_job.hpp"

namespace skillforge::kernel {

// `executed` (when given): the path the agent really walked, drawn over the predicted one, with
// `summary` as a second title line.
std::string renderPlanSvg(const PlanningSpec& spec, const PlanOutcome& outcome, const std::string& title,
                          const std::vector<PlanPose>* executed = nullptr, const std::string& summary = "");

}  // namespace skillforge::kernel
