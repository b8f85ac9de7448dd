// Executing a plan on a simulator (issue #7, thesis §4.3.3 and §4.3.8): the agent is beamed to
// the plan's start, plans, and runs the plan's behaviours through a Sequence Behaviour, planning
// again from where it really is after every behaviour (or every cycle, as the thesis did), until
// it stands at the goal within the tolerances, falls, or runs out of time. The agent's pose is
// the simulator's ground truth, standing in for the thesis's self-localization.
//   execution = {
//     simulator = { name = "simbody"; mode = "fast"; };
//     prepare = "../behaviors/stand.xml";   # run after the beam
//     replan = "behaviour";                 # or "cycle", or "deviation" (replanPosition, replanOrientation)
//     maxTime = 180.0;                      # simulated seconds
//   };
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/behaviour_loader.hpp"
#include "experiment/experiment.hpp"
#include "planning/plan_job.hpp"

namespace skillforge::kernel {

struct ExecutionOutcome {
  PlanOutcome first_plan;             // the plan made at the start
  std::vector<std::string> executed;  // the behaviours run, in order
  std::vector<PlanPose> path;         // the agent every cycle, from the start
  double duration_s = 0;              // simulated, from the first behaviour to the end
  PlanPose final_pose;
  double position_error_m = 0, orientation_error_deg = 0;
  bool reached_goal = false, fell = false;
  int replans = 0;
  double min_obstacle_distance_m = std::numeric_limits<double>::infinity();  // agent centre to obstacle centre
  double planning_time_ms = 0;        // all plans together
  // The slowest plan after the first (whose time is in first_plan, with a fresh process's
  // cold memory): replanning every cycle, each must fit in a cycle.
  double max_replanning_time_ms = 0;
  std::string failure;                // why it stopped short of the goal (empty: it reached it)
};

class PlanExecutor {
 public:
  static SettingsSchema schema();
  // Reads the job's `execution` group and loads every action's behaviour. Throws InputError for
  // an action of the domain without a behaviour (Behaviours = { ... } in the domain file).
  // `simulator` (from --simulator FILE) replaces the execution's simulator group.
  PlanExecutor(const PlanJob& job, PluginRegistry& registry, const std::optional<Value>& simulator = std::nullopt);

  // `diagnostics_dir`: where the simulator may leave what a user needs to debug a failure.
  ExecutionOutcome execute(std::uint64_t seed, const CycleObserver& observer = {},
                           const std::string& diagnostics_dir = {}) const;

 private:
  const PlanJob& job_;
  SelectedPlugin simulator_;
  std::map<std::string, LoadedBehaviour> behaviours_;
  LoadedBehaviour prepare_;
  bool replan_every_cycle_ = false, replan_on_deviation_ = false;
  double replan_position_m_ = 0.1, replan_orientation_deg_ = 15;
  double max_time_s_ = 180, wait_before_s_ = 0.5;
  JointControllerDefaults controller_;
};

nlohmann::ordered_json toJson(const ExecutionOutcome& outcome);

}  // namespace skillforge::kernel
