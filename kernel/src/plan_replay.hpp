// A plan as a replay: the agent (a box with a nose showing its heading) moved along the plan's
// predicted poses, each action taking its domain time; the obstacles, the path and the goal.
// It shows what the planner predicts, not a simulation (executing plans is issue #7's).
#pragma once

#include "plan_job.hpp"
#include "replay.hpp"

namespace skillforge::kernel {

Replay planReplay(const PlanJob& job, const PlanOutcome& plan);

}  // namespace skillforge::kernel
