// `skillforge plan`: one planning problem from a config, solved by a search plugin.
//   domain = "../domains/domain_I.cfg";
//   search = { name = "astar"; };
//   start = { x = -3.8; y = 0.0; theta = 0.0; };
//   ball  = { x = 4.0; y = 0.0; };
//   goal  = { x = 3.5; y = 0.0; theta = 0.0; positionTolerance = 0.2; orientationTolerance = 15.0; };
//   obstacles = ( [1.0, -0.8], [-1.0, 0.2] );
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/plugin_registry.hpp"
#include "core/plugin_selection.hpp"
#include "planning/planning_problem.hpp"
#include "skillforge/search.hpp"

namespace skillforge::kernel {

struct PlanOutcome {
  std::vector<std::string> actions;
  std::vector<PlanPose> poses;  // the start, then after each action (predicted)
  double predicted_duration_s = 0;
  PlanPose final_pose;
  double position_error_m = 0, orientation_error_deg = 0;
  bool reached_goal = false;
  std::string stop_reason;  // why the search stopped short of the goal (empty when it reached it)
  std::size_t expanded = 0;
  double setup_ms = 0;          // making the problem
  double planning_time_ms = 0;  // the search's own time
  double cost = 0;              // in the planner's units (eq. 4.4 + 4.8)
  double suboptimality_bound = 1;  // the cost is at most this x the cheapest (infinite: unknown)
  double clearance_m = 0;       // the least distance of the path to an obstacle (infinite: none)
  double position_tolerance_m = 0, orientation_tolerance_deg = 0;  // as used (after goal.adaptive)
};

class PlanJob {
 public:
  static SettingsSchema schema();
  // Throws InputError for anything wrong in the config, its domain or its search plugin.
  PlanJob(const std::filesystem::path& config_file, PluginRegistry& registry);

  PlanOutcome plan() const { return plan(spec_); }
  // The same problem from another start (replanning as the plan is executed).
  PlanOutcome plan(const PlanningSpec& spec) const;
  // The `execution` group (PlanExecutor reads it) and the run's seed.
  const Value& execution() const { return execution_; }
  std::uint64_t seed() const { return seed_; }
  const std::string& name() const { return name_; }
  const PlanningSpec& spec() const { return spec_; }
  const PlanningDomain& domain() const { return domain_; }
  std::string searchName() const { return search_.plugin->info().name; }
  const SearchLimits& limits() const { return limits_; }

 private:
  std::string name_;
  PlanningDomain domain_;
  PlanningSpec spec_;
  SearchLimits limits_;
  SelectedPlugin search_;
  std::unique_ptr<SearchMethod> method_;
  Value execution_;
  std::uint64_t seed_ = 1;
};

nlohmann::ordered_json toJson(const PlanOutcome& outcome);

}  // namespace skillforge::kernel
