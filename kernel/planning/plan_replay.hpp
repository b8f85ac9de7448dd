// A plan as a replay: the agent (a box with a nose showing its heading) moved along the plan's
// predicted poses, each action taking its domain time; the obstacles, the path and the goal.
// It shows what the planner predicts; `plan --execute --record` records the simulation instead
// and adds the same overlay.
#pragma once

#include "planning/plan_job.hpp"
#include "report/replay.hpp"

namespace skillforge::kernel {

Replay planReplay(const PlanJob& job, const PlanOutcome& plan);

// The obstacles, the plan's predicted path and the goal, drawn over any replay.
void addPlanOverlay(Replay& replay, const PlanningSpec& spec, const PlanOutcome& plan);

}  // namespace skillforge::kernel
