// skillforge plan CONFIG [--json] [--out DIR]: plan a behaviour sequence, print it and draw it.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "plan_job.hpp"
#include "plan_replay.hpp"
#include "plan_svg.hpp"
#include "skillforge/error.hpp"

namespace skillforge::cli {

void addPlanCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("plan", "Plan the behaviours that bring the agent to a pose, and draw the plan");
  struct Args {
    std::string config, out, record;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("CONFIG", args->config, "the plan config")->required();
  cmd->add_flag("--json", args->json, "print the plan as JSON");
  cmd->add_option("--out", args->out, "where trajectory.svg goes (default: runs/<name>)");
  cmd->add_option("--record", args->record, "record the plan as a replay for `skillforge view` (the predicted poses)");
  cmd->callback([args, &exit_code] {
    kernel::PluginRegistry registry(kernel::PluginRegistry::defaultSearchPath());
    kernel::PlanJob job(args->config, registry);
    const kernel::PlanOutcome plan = job.plan();
    const std::filesystem::path dir =
        args->out.empty() ? std::filesystem::path("runs") / job.name() : std::filesystem::path(args->out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    std::ofstream svg(dir / "trajectory.svg");
    if (!svg) throw InputError((dir / "trajectory.svg").string() + ": cannot write the picture");
    svg << kernel::renderPlanSvg(job.spec(), plan, job.name() + " (" + job.searchName() + ")");
    if (!args->record.empty()) kernel::writeReplay(kernel::planReplay(job, plan), args->record);
    if (args->json) {
      std::cout << kernel::toJson(plan).dump(2) << '\n';
    } else {
      std::cout << (plan.reached_goal ? "plan" : "no plan reaches the goal; the plan nearest to it") << ": ";
      for (std::size_t i = 0; i < plan.actions.size(); ++i) std::cout << (i ? " " : "") << plan.actions[i];
      std::cout << '\n' << std::fixed << std::setprecision(3)
                << "predicted duration  " << plan.predicted_duration_s << " s (" << plan.actions.size() << " actions)\n"
                << "predicted final pose (" << plan.final_pose.x_m << ", " << plan.final_pose.y_m << ") m, "
                << plan.final_pose.theta_deg << " deg; error " << plan.position_error_m << " m, "
                << plan.orientation_error_deg << " deg\n"
                << "expanded            " << plan.expanded << " states in " << plan.planning_time_ms << " ms\n"
                << "picture             " << (dir / "trajectory.svg").string() << '\n';
    }
    exit_code = 0;
  });
}

}  // namespace skillforge::cli
