#include "planning/plan_execution.hpp"

#include <chrono>
#include <cmath>

#include "core/config_file.hpp"
#include "core/plugin_objects.hpp"
#include "core/plugin_selection.hpp"
#include "experiment/sequence_skill.hpp"

namespace skillforge::kernel {
namespace {

PlanPose poseOf(const GroundTruth& truth) {
  return {truth.torso_position_m.x, truth.torso_position_m.y, truth.torso_heading_deg};
}

}  // namespace

SettingsSchema PlanExecutor::schema() {
  return {
      {"simulator", Value::group(), pluginGroupHelp(PluginKind::Simulator, "the simulator")},
      {"prepare", Value(""), "a behaviour run right after the beam (relative to this config; empty: none)"},
      {"waitBefore", Value(0.5), "seconds to stand after it, before the first plan", 0, 60},
      {"replan", Value("behaviour"),
       "plan again after every \"behaviour\", every \"cycle\" (the thesis), or on \"deviation\" from the plan's poses"},
      {"replanPosition", Value(0.1), "with replan = \"deviation\": plan again when the agent is this far (m) from where the plan put it", 0, 100},
      {"replanOrientation", Value(15.0), "with replan = \"deviation\": ... or its heading this far (deg) from the plan's", 0, 180},
      {"maxTime", Value(180.0), "give up after this many simulated seconds", 0.02, 3600},
      {"controllerGain", Value(20.0), "the joint controller's default kp, 1/s", 0, 1000},
  };
}

PlanExecutor::PlanExecutor(const PlanJob& job, PluginRegistry& registry, const std::optional<Value>& simulator)
    : job_(job) {
  const Settings s = applySchema(job.execution(), schema(), "the execution");
  simulator_ = selectSimulator(registry, s.at("simulator"), simulator);
  const Value& replan = s.at("replan");
  if (replan.asString() != "behaviour" && replan.asString() != "cycle" && replan.asString() != "deviation")
    throw InputError(replan.where.describe() + ": 'replan' must be \"behaviour\", \"cycle\" or \"deviation\"");
  replan_every_cycle_ = replan.asString() == "cycle";
  replan_on_deviation_ = replan.asString() == "deviation";
  replan_position_m_ = s.real("replanPosition");
  replan_orientation_deg_ = s.real("replanOrientation");
  max_time_s_ = s.real("maxTime");
  wait_before_s_ = s.real("waitBefore");
  controller_.kp = s.real("controllerGain");
  if (const Value& prepare = s.at("prepare"); !prepare.asString().empty())
    prepare_ = loadBehaviour(registry, resolveConfigPath(prepare), prepare);
  const PlanningDomain& domain = job.domain();
  for (const PlanAction& action : domain.actions) {
    if (action.behaviour.empty())
      throw InputError(domain.file.string() + ": action '" + action.name +
                       "' has no behaviour to execute; add Behaviours = { " + action.name +
                       " = \"....xml\"; ... }; to the domain (skillforge calibrate writes it)");
    Value where(action.behaviour.string());
    where.path = "Behaviours." + action.name;
    behaviours_.emplace(action.name, loadBehaviour(registry, action.behaviour, where));
  }
  checkSimulator(*simulator_.plugin, SimulatorContext{simulator_.settings, 0, {}});  // bad settings fail now
}

ExecutionOutcome PlanExecutor::execute(std::uint64_t seed, const CycleObserver& observer,
                                       const std::string& diagnostics_dir) const {
  ExecutionOutcome out;
  const std::unique_ptr<Simulator> sim =
      makeSimulator(*simulator_.plugin, SimulatorContext{simulator_.settings, seed, diagnostics_dir});
  const PlanningSpec& spec = job_.spec();
  const double h = sim->cycle_s();
  JointController controller(controller_);
  const auto step = [&](const JointVelocities& command) {
    sim->step(command);
    if (observer) observer(*sim, sim->perception(), sim->groundTruth(), command);
  };

  double start_time = 0;
  SequenceSkill sequence("PlanExecution");
  std::optional<std::size_t> previous = spec.start_previous;
  std::string running;  // the behaviour the sequence runs now
  int plans = 0;
  PlanOutcome plan;           // the plan being followed
  std::size_t plan_step = 0;  // its actions run so far

  // Plans from where the agent is; the first action, or nothing at the goal or when stuck.
  const auto planFromHere = [&](const PlanPose& here, std::optional<std::size_t> doing) {
    PlanningSpec now = spec;
    now.start = here;
    now.start_previous = doing;
    const PlanOutcome made = job_.plan(now);
    if (plans++ == 0) out.first_plan = made;
    out.planning_time_ms += made.planning_time_ms;
    if (plans > 1) out.max_replanning_time_ms = std::max(out.max_replanning_time_ms, made.planning_time_ms);
    return made;
  };
  const auto atGoal = [&](const PlanPose& p) {
    return std::hypot(p.x_m - spec.goal.x_m, p.y_m - spec.goal.y_m) <= spec.position_tolerance_m &&
           headingDifference(p.theta_deg, spec.goal.theta_deg) <= spec.orientation_tolerance_deg;
  };

  try {
    sim->reset(seed);
    sim->beamAgent(spec.start.x_m, spec.start.y_m, spec.start.theta_deg);
    sim->placeBall({spec.ball.x_m, spec.ball.y_m, kBallRadius_m}, {});
    controller.reset(sim->perception());
    if (prepare_.model) {
      const std::unique_ptr<Skill> prepare = prepare_.build();
      prepare->start(sim->perception());
      for (double t = 0; !prepare->finished() && t < max_time_s_; t += h)
        step(controller.command(prepare->execute(sim->perception()), sim->perception(), h));
    }
    for (double t = h / 2; t < wait_before_s_; t += h) step(controller.hold(sim->perception(), h));
    start_time = sim->perception().time_s;
    sequence.start(sim->perception());
    while (true) {
      const GroundTruth truth = sim->groundTruth();
      const PlanPose here = poseOf(truth);
      out.path.push_back(here);
      for (const PlanPoint& o : spec.obstacles)
        out.min_obstacle_distance_m = std::min(out.min_obstacle_distance_m, std::hypot(here.x_m - o.x_m, here.y_m - o.y_m));
      if (truth.fallen) {
        out.fell = true;
        out.failure = "the agent fell";
        break;
      }
      if (sim->perception().time_s - start_time > max_time_s_) {
        out.failure = "not at the goal after maxTime = " + std::to_string(max_time_s_) + " s";
        break;
      }
      if (sequence.betweenBehaviours()) {
        if (!running.empty()) previous = job_.domain().index(running);
        if (atGoal(here)) {
          out.reached_goal = true;
          break;
        }
        // Keep to the plan while the agent is where it said (replan = "deviation"): a plan made
        // afresh from a pose a little off may start otherwise (a turn the other way, say),
        // and every change of walk is a chance to fall.
        const bool on_course = replan_on_deviation_ && plan_step > 0 && plan_step < plan.actions.size() &&
                               plan_step < plan.poses.size() &&
                               std::hypot(here.x_m - plan.poses[plan_step].x_m, here.y_m - plan.poses[plan_step].y_m) <=
                                   replan_position_m_ &&
                               headingDifference(here.theta_deg, plan.poses[plan_step].theta_deg) <= replan_orientation_deg_;
        if (!on_course) {
          plan = planFromHere(here, previous);
          plan_step = 0;
        }
        if (plan.actions.empty()) {
          out.failure = "the planner finds no action that brings the agent nearer to the goal" +
                        (plan.stop_reason.empty() ? std::string() : " (" + plan.stop_reason + ")");
          break;
        }
        std::vector<std::unique_ptr<Skill>> next;
        next.push_back(behaviours_.at(plan.actions[plan_step]).build());
        sequence.replace(std::move(next));
        running = plan.actions[plan_step++];
        out.executed.push_back(running);
      } else if (replan_every_cycle_) {
        const PlanOutcome again = planFromHere(here, job_.domain().index(running));
        if (!again.actions.empty() && again.actions.front() != running) sequence.stop();
      }
      step(controller.command(sequence.execute(sim->perception()), sim->perception(), h));
    }
  } catch (const std::exception& e) {
    out.failure = e.what();
  }
  const GroundTruth final_truth = sim->groundTruth();
  out.final_pose = poseOf(final_truth);
  out.duration_s = sim->perception().time_s - start_time;
  out.position_error_m = std::hypot(out.final_pose.x_m - spec.goal.x_m, out.final_pose.y_m - spec.goal.y_m);
  out.orientation_error_deg = headingDifference(out.final_pose.theta_deg, spec.goal.theta_deg);
  out.replans = std::max(0, plans - 1);
  return out;
}

nlohmann::ordered_json toJson(const ExecutionOutcome& o) {
  nlohmann::ordered_json j = {
      {"reached_goal", o.reached_goal},
      {"failure", o.failure.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(o.failure)},
      {"executed_duration_s", o.duration_s},
      {"predicted_duration_s", o.first_plan.predicted_duration_s},
      {"final_pose", {{"x", o.final_pose.x_m}, {"y", o.final_pose.y_m}, {"theta_deg", o.final_pose.theta_deg}}},
      {"position_error_m", o.position_error_m},
      {"orientation_error_deg", o.orientation_error_deg},
      {"fell", o.fell},
      {"replans", o.replans},
      {"behaviours", o.executed.size()},
      {"min_obstacle_distance_m",
       std::isfinite(o.min_obstacle_distance_m) ? nlohmann::ordered_json(o.min_obstacle_distance_m) : nlohmann::ordered_json()},
      {"planning_time_ms", o.planning_time_ms},
      {"max_replanning_time_ms", o.max_replanning_time_ms},
      {"executed", o.executed},
  };
  return j;
}

}  // namespace skillforge::kernel
