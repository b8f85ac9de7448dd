// A plan drawn over the field, seen from above, like the thesis's figures 4.6-4.15: the
// obstacles with the radius they repel within, the start and goal poses, the ball, and the
// predicted path with the agent's heading at each step.
#pragma once

#include <string>

#include "plan_job.hpp"

namespace skillforge::kernel {

std::string renderPlanSvg(const PlanningSpec& spec, const PlanOutcome& outcome, const std::string& title);

}  // namespace skillforge::kernel
