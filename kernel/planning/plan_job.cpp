#include "planning/plan_job.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "core/config_file.hpp"
#include "core/plugin_objects.hpp"
#include "planning/obstacle_enclosure.hpp"

namespace skillforge::kernel {
namespace {

constexpr double kInsideObstacle_m = 0.3;  // a goal this near an obstacle's centre is in it

PlanPose pose(const Value& group, const char* what) {
  const SettingsSchema schema = {
      requiredSetting("x", Value(0.0), std::string(what) + " x, m"),
      requiredSetting("y", Value(0.0), std::string(what) + " y, m"),
      {"theta", Value(0.0), std::string(what) + " heading, deg (0 faces +x, counter-clockwise)"},
  };
  const Settings s = applySchema(group, schema, std::string("the ") + what);
  return {s.real("x"), s.real("y"), s.real("theta")};
}

}  // namespace

SettingsSchema PlanJob::schema() {
  return {
      {"name", Value("plan"), "names the plan (its folder for trajectory.svg)"},
      listSetting("plugins", Value::Type::String, {}, "plugin files to load besides the search path"),
      requiredSetting("domain", Value(""), "the planning domain file (relative to this config)"),
      {"search", Value::group(), pluginGroupHelp(PluginKind::SearchMethod, "the search plugin")},
      {"limits", Value::group(), "{ maxExpansions = 100000; maxTime = 0; } (maxTime in s, 0: no wall-clock limit)"},
      requiredSetting("start", Value::group(), "{ x; y; theta; previous = \"Front\" (optional) }"),
      {"ball", Value::group(), "{ x; y; } where the ball is (default: the goal, 0.5 m ahead)"},
      requiredSetting("goal", Value::group(),
                      "{ x; y; theta; positionTolerance; orientationTolerance; adaptive; ball = { x; y; } }"),
      listSetting("obstacles", Value::Type::List, {}, "obstacle centres: ( [x, y], ... )"),
      {"obstacleRadius", Value(1.0), "how far an obstacle penalizes states, m (eq. 4.7's r)", 0.01, 100},
      {"obstacleWeight", Value(1.0), "the penalty's weight against the normalized time", 0, 1e6},
      {"obstacleClearance", Value(0.0), "no state and no move between states nearer an obstacle than this, m (0: none)", 0, 100},
      {"switchCost", Value(0.0), "seconds a change of action costs on top of its time (a change of walk is where walks fall)", 0, 1e3},
      {"heuristic", Value("time"), "\"time\" (never overestimates: A* plans are the cheapest) or \"thesis\" (eq. 4.5-4.6)"},
      {"seed", Value(1), "the seed of an execution's noise (--execute)", 0},
      {"execution", Value::group(), "how `plan --execute` runs the plan: { simulator; prepare; replan; maxTime; }"},
      {"resolution", Value::group(), "{ position = m; orientation = deg; } telling states apart (default: half the tolerances)"},
  };
}

PlanJob::PlanJob(const std::filesystem::path& config_file, PluginRegistry& registry) {
  const Settings given = readConfigFile(config_file);
  const Settings config = applySchema(given, schema(), "a plan config");
  name_ = config.text("name");
  seed_ = static_cast<std::uint64_t>(config.integer("seed"));
  execution_ = config.at("execution");
  for (const Value& file : config.at("plugins").items()) registry.addFile(file);
  domain_ = PlanningDomain::read(resolveConfigPath(config.at("domain")));

  const Settings start = applySchema(config.at("start"), {
      requiredSetting("x", Value(0.0), "start x, m"),
      requiredSetting("y", Value(0.0), "start y, m"),
      {"theta", Value(0.0), "start heading, deg (0 faces +x, counter-clockwise)"},
      {"previous", Value(""), "the action the agent is doing as the plan starts (for PreviousActions)"}}, "the start");
  spec_.start = {start.real("x"), start.real("y"), start.real("theta")};
  if (const Value& previous = start.at("previous"); !previous.asString().empty()) {
    const std::size_t k = domain_.index(previous.asString());
    if (k == SIZE_MAX)
      throw InputError(previous.where.describe() + ": start.previous = '" + previous.asString() +
                       "' names no action of " + domain_.file.string());
    spec_.start_previous = k;
  }

  const Value& goal_group = config.at("goal");
  const SettingsSchema goal_schema = {
      requiredSetting("x", Value(0.0), "goal x, m"),
      requiredSetting("y", Value(0.0), "goal y, m"),
      {"theta", Value(0.0), "goal heading, deg"},
      {"positionTolerance", Value(0.2), "how near the goal position is near enough, m", 0.001, 100},
      {"orientationTolerance", Value(15.0), "how near the goal heading is near enough, deg", 0.01, 180},
      {"adaptive", Value(0.05), "the position tolerance grows to this fraction of the start's distance (§4.3.6; 0 = off)", 0, 1},
      {"ball", Value::group(), "{ x; y; } where the ball must end (optional)"},
      {"ballTolerance", Value(0.2), "how near the ball's goal is near enough, m", 0.001, 100},
  };
  const Settings goal = applySchema(goal_group, goal_schema, "the goal");
  spec_.goal = {goal.real("x"), goal.real("y"), goal.real("theta")};
  spec_.position_tolerance_m = goal.real("positionTolerance");
  spec_.orientation_tolerance_deg = goal.real("orientationTolerance");
  spec_.adaptive_fraction = goal.real("adaptive");
  spec_.ball_tolerance_m = goal.real("ballTolerance");
  if (!goal.at("ball").members().empty()) {
    const PlanPose b = pose(goal.at("ball"), "ball goal");
    spec_.ball_goal = PlanPoint{b.x_m, b.y_m};
  }
  if (!config.at("ball").members().empty()) {
    const PlanPose b = pose(config.at("ball"), "ball");
    spec_.ball = {b.x_m, b.y_m};
  } else {  // the thesis's experiments: the goal is 0.5 m behind the ball, facing it
    const double t = spec_.goal.theta_deg * 3.14159265358979323846 / 180;
    spec_.ball = {spec_.goal.x_m + 0.5 * std::cos(t), spec_.goal.y_m + 0.5 * std::sin(t)};
  }
  for (const Value& o : config.at("obstacles").items()) {
    if (!o.is(Value::Type::List) || o.items().size() != 2 || !o.items()[0].isNumber() || !o.items()[1].isNumber())
      throw InputError(o.where.describe() + ": an obstacle is [x, y] (metres)");
    const PlanPoint p{o.items()[0].asFloat(), o.items()[1].asFloat()};
    const double from_goal = std::hypot(p.x_m - spec_.goal.x_m, p.y_m - spec_.goal.y_m);
    if (from_goal < kInsideObstacle_m)
      throw InputError(goal_group.where.describe() + ": the goal is inside the obstacle at " + o.where.describe() +
                       " (within 0.3 m of its centre); move the goal or the obstacle");
    if (from_goal < config.real("obstacleClearance")) {
      std::ostringstream text;
      text << goal_group.where.describe() << ": the goal is " << from_goal << " m from the obstacle at "
           << o.where.describe() << ", inside obstacleClearance = " << config.real("obstacleClearance")
           << " m; move the goal or lower the clearance";
      throw InputError(text.str());
    }
    spec_.obstacles.push_back(p);
  }
  spec_.obstacle_clearance_m = config.real("obstacleClearance");
  spec_.obstacle_radius_m = config.real("obstacleRadius");
  spec_.obstacle_weight = config.real("obstacleWeight");
  spec_.switch_cost_s = config.real("switchCost");
  const Value& heuristic = config.at("heuristic");
  if (heuristic.asString() == "time") spec_.heuristic = PlanHeuristic::Time;
  else if (heuristic.asString() == "thesis") spec_.heuristic = PlanHeuristic::Thesis;
  else throw InputError(heuristic.where.describe() + ": 'heuristic' must be \"time\" or \"thesis\"");
  const Settings resolution = applySchema(config.at("resolution"), {
      {"position", Value(0.0), "m (0: half the position tolerance)", 0, 100},
      {"orientation", Value(0.0), "deg (0: half the orientation tolerance)", 0, 180}}, "the resolution");
  spec_.key_position_m = resolution.real("position");
  spec_.key_orientation_deg = resolution.real("orientation");

  const Settings limits = applySchema(config.at("limits"), {
      {"maxExpansions", Value(100000), "states expanded at most", 1, 100000000},
      {"maxTime", Value(0.0), "wall-clock seconds at most, a safety net (0: none, so the same problem gives the same plan on any machine)", 0, 3600}}, "the limits");
  limits_.max_expansions = static_cast<std::size_t>(limits.integer("maxExpansions"));
  if (limits.real("maxTime") > 0) limits_.max_time_s = limits.real("maxTime");

  search_ = selectPlugin(registry, PluginKind::SearchMethod, config.at("search"));
  method_ = makeSearchMethod(*search_.plugin, SearchMethodContext{search_.settings});
}

namespace {

std::string stopReason(const SearchResult& r, const SearchLimits& limits) {
  std::ostringstream text;
  switch (r.stop) {
    case SearchStop::Goal: return "";
    case SearchStop::Expansions:
      text << "limits.maxExpansions = " << limits.max_expansions << " ran out before the goal; raise it";
      return text.str();
    case SearchStop::Time:
      text << "limits.maxTime = " << limits.max_time_s << " s ran out before the goal; raise it or set it to 0";
      return text.str();
    case SearchStop::Exhausted: break;
  }
  return "no sequence of the domain's actions reaches the goal within the tolerances (every reachable state was tried)";
}

std::string enclosedReason(const Enclosure& e, const PlanningSpec& spec) {
  std::ostringstream text;
  text << "the goal is enclosed: the obstacles at";
  for (std::size_t k = 0; k < e.ring.size(); ++k) {
    const PlanPoint& o = spec.obstacles[e.ring[k]];
    text << (k ? ", " : " ") << "(" << o.x_m << ", " << o.y_m << ")";
  }
  text << " with obstacleClearance = " << spec.obstacle_clearance_m
       << " m close every way between the start and it; move the goal or lower the clearance";
  return text.str();
}

// JSON has no infinity: null says "none" (no obstacle) or "unknown" (greedy's bound).
nlohmann::ordered_json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; }

double millisecondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

PlanOutcome PlanJob::plan(const PlanningSpec& spec) const {
  PlanOutcome out;
  const auto made = std::chrono::steady_clock::now();
  PlanningProblem problem(domain_, spec);
  const Enclosure enclosure = findEnclosure({spec.start.x_m, spec.start.y_m}, {spec.goal.x_m, spec.goal.y_m},
                                            problem.positionTolerance_m(), spec.obstacles, spec.obstacle_clearance_m);
  out.setup_ms = millisecondsSince(made);
  const auto started = std::chrono::steady_clock::now();
  SearchResult result;
  if (enclosure.enclosed) result.states.push_back(problem.initial());  // no search: the plan stays put
  else result = method_->solve(problem, limits_);
  out.planning_time_ms = millisecondsSince(started);
  out.reached_goal = result.reached_goal;
  out.stop_reason = enclosure.enclosed ? enclosedReason(enclosure, spec) : result.reached_goal ? "" : stopReason(result, limits_);
  out.expanded = result.expansions;
  out.cost = result.cost;
  out.suboptimality_bound = result.suboptimality_bound;
  out.position_tolerance_m = problem.positionTolerance_m();
  out.orientation_tolerance_deg = problem.orientationTolerance_deg();
  for (const StateId id : result.states) out.poses.push_back(problem.state(id).agent);
  for (const ActionId a : result.actions) {
    out.actions.push_back(domain_.actions.at(a).name);
    out.predicted_duration_s += domain_.actions.at(a).time_s;
  }
  out.final_pose = out.poses.empty() ? spec.start : out.poses.back();
  out.position_error_m = std::hypot(out.final_pose.x_m - spec.goal.x_m, out.final_pose.y_m - spec.goal.y_m);
  out.orientation_error_deg = headingDifference(out.final_pose.theta_deg, spec.goal.theta_deg);
  out.clearance_m = pathClearance(out.poses, spec.obstacles);
  return out;
}

nlohmann::ordered_json toJson(const PlanOutcome& o) {
  return {{"actions", o.actions},
          {"predicted_duration_s", o.predicted_duration_s},
          {"final_pose", {{"x", o.final_pose.x_m}, {"y", o.final_pose.y_m}, {"theta_deg", o.final_pose.theta_deg}}},
          {"position_error_m", o.position_error_m},
          {"orientation_error_deg", o.orientation_error_deg},
          {"reached_goal", o.reached_goal},
          {"stop_reason", o.stop_reason},
          {"cost", o.cost},
          {"suboptimality_bound", finiteOrNull(o.suboptimality_bound)},
          {"clearance_m", finiteOrNull(o.clearance_m)},
          {"position_tolerance_m", o.position_tolerance_m},
          {"orientation_tolerance_deg", o.orientation_tolerance_deg},
          {"expanded", o.expanded},
          {"setup_ms", o.setup_ms},
          {"planning_time_ms", o.planning_time_ms}};
}

}  // namespace skillforge::kernel
