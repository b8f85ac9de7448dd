// skillforge plan CONFIG [--json] [--out DIR] [--execute [--seed N]] [--record FILE]: plan a behaviour
// sequence, print it and draw it; with --execute, run it on the simulator, replanning.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "experiment_options.hpp"
#include "planning/plan_execution.hpp"
#include "planning/plan_job.hpp"
#include "planning/plan_replay.hpp"
#include "planning/plan_svg.hpp"
#include "report/replay_recorder.hpp"
#include "skillforge/error.hpp"

namespace skillforge::cli {

namespace {

void printPlan(const kernel::PlanOutcome& plan, const std::filesystem::path& picture) {
  std::cout << (plan.reached_goal ? "plan" : "no plan reaches the goal; the plan nearest to it") << ": ";
  for (std::size_t i = 0; i < plan.actions.size(); ++i) std::cout << (i ? " " : "") << plan.actions[i];
  std::cout << '\n' << std::fixed << std::setprecision(3)
            << "predicted duration  " << plan.predicted_duration_s << " s (" << plan.actions.size() << " actions)\n"
            << "predicted final pose (" << plan.final_pose.x_m << ", " << plan.final_pose.y_m << ") m, "
            << plan.final_pose.theta_deg << " deg; error " << plan.position_error_m << " m, "
            << plan.orientation_error_deg << " deg\n"
            << "cost                " << plan.cost;
  if (plan.reached_goal && plan.suboptimality_bound <= 1) std::cout << " (the cheapest)";
  else if (plan.reached_goal && std::isfinite(plan.suboptimality_bound))
    std::cout << " (at most " << plan.suboptimality_bound << " x the cheapest)";
  std::cout << '\n';
  if (std::isfinite(plan.clearance_m)) std::cout << "nearest obstacle    " << plan.clearance_m << " m along the path\n";
  std::cout << "expanded            " << plan.expanded << " states in " << plan.planning_time_ms << " ms (set-up "
            << plan.setup_ms << " ms)\n";
  if (!plan.stop_reason.empty()) std::cout << "stopped             " << plan.stop_reason << '\n';
  std::cout << "picture             " << picture.string() << '\n';
}

}  // namespace

void addPlanCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("plan", "Plan the behaviours that bring the agent to a pose, and draw the plan");
  struct Args {
    std::string config, out, record, simulator;
    bool json = false, execute = false;
    std::optional<std::uint64_t> seed;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("CONFIG", args->config, "the plan config")->required();
  cmd->add_flag("--json", args->json, "print the plan as JSON");
  cmd->add_option("--out", args->out, "where trajectory.svg goes (default: runs/<name>)");
  cmd->add_flag("--execute", args->execute,
                "execute the plan on the simulator of the config's `execution` group, replanning as it goes");
  cmd->add_option("--record", args->record,
                  "record a replay for `skillforge view`: the predicted poses, or with --execute the simulation");
  addSimulatorOption(*cmd, args->simulator)->needs(cmd->get_option("--execute"));
  addSeedOption(*cmd, args->seed, "override the config's seed (the execution's noise)")
      ->needs(cmd->get_option("--execute"));
  cmd->callback([args, &exit_code] {
    kernel::PluginRegistry registry(kernel::PluginRegistry::defaultSearchPath());
    kernel::PlanJob job(args->config, registry);
    // An execution's behaviours and simulator are checked before anything is written.
    std::optional<kernel::PlanExecutor> executor;
    if (args->execute) executor.emplace(job, registry, simulatorReplacement(args->simulator));
    const kernel::PlanOutcome plan = job.plan();
    const std::filesystem::path dir =
        args->out.empty() ? std::filesystem::path("runs") / job.name() : std::filesystem::path(args->out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const std::filesystem::path picture = dir / "trajectory.svg";
    std::ofstream svg(picture);
    if (!svg) throw InputError(picture.string() + ": cannot write the picture");
    const std::string title = job.name() + " (" + job.searchName() + ")";
    if (!args->execute) {
      svg << kernel::renderPlanSvg(job.spec(), plan, title);
      if (!args->record.empty()) kernel::writeReplay(kernel::planReplay(job, plan), args->record);
      if (args->json) std::cout << kernel::toJson(plan).dump(2) << '\n';
      else printPlan(plan, picture);
      exit_code = 0;
      return;
    }
    kernel::ReplayRecorder recorder(title + ", executed");
    const kernel::ExecutionOutcome run =
        executor->execute(args->seed.value_or(job.seed()),
                          args->record.empty() ? kernel::CycleObserver{} : recorder.observer(), dir.string());
    std::ostringstream summary;
    summary << std::fixed << std::setprecision(1) << "executed in " << run.duration_s << " s, " << run.executed.size()
            << " behaviours, " << run.replans << " replans, final error " << std::setprecision(2) << run.position_error_m
            << " m " << std::setprecision(1) << run.orientation_error_deg << " deg" << (run.fell ? ", FELL" : "");
    svg << kernel::renderPlanSvg(job.spec(), plan, title, &run.path, summary.str());
    if (!args->record.empty()) {
      kernel::Replay replay = recorder.replay();
      kernel::addPlanOverlay(replay, job.spec(), plan);
      kernel::writeReplay(replay, args->record);
    }
    if (args->json) {
      std::cout << nlohmann::ordered_json{{"plan", kernel::toJson(plan)}, {"execution", kernel::toJson(run)}}.dump(2) << '\n';
    } else {
      printPlan(plan, picture);
      std::cout << std::fixed << std::setprecision(3) << (run.reached_goal ? "executed: goal reached" : "executed: goal NOT reached: " + run.failure) << '\n'
                << "executed duration   " << run.duration_s << " s (" << run.executed.size() << " behaviours, "
                << run.replans << " replans)\n"
                << "final pose          (" << run.final_pose.x_m << ", " << run.final_pose.y_m << ") m, "
                << run.final_pose.theta_deg << " deg; error " << run.position_error_m << " m, "
                << run.orientation_error_deg << " deg\n"
                << "fell                " << (run.fell ? "yes" : "no") << '\n';
      if (std::isfinite(run.min_obstacle_distance_m))
        std::cout << "nearest obstacle    " << run.min_obstacle_distance_m << " m (agent centre to obstacle centre)\n";
    }
    exit_code = run.reached_goal ? 0 : 1;
  });
}

}  // namespace skillforge::cli
