// skillforge run CONFIG [--json] [--seed N]: run the configured behaviour numExp times and print
// what each experiment measured.
#include <chrono>
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "experiment/experiment_json.hpp"
#include "experiment/run_summary.hpp"
#include "experiment/trace_writer.hpp"
#include "experiment_options.hpp"
#include "optimization/run_job.hpp"
#include "report/replay_recorder.hpp"
#include "report/trajectory_plot.hpp"

namespace skillforge::cli {
namespace {

void printText(const skillforge::ExperimentOutcome& d, int k, std::ostream& out) {
  auto xyz = [](const Vec3& v) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(3) << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return s.str();
  };
  out << "experiment " << k << (d.failure.empty() ? "" : "  FAILED: " + d.failure) << '\n'
      << std::fixed << std::setprecision(3)
      << "  behaviour duration   " << d.behaviour_duration_s << " s\n"
      << "  fell                 " << (d.fell ? "yes" : "no") << '\n'
      << "  stabilization        " << d.stabilization_time_s << " s" << (d.stabilized ? "" : " (timed out)") << '\n'
      << "  agent initial / final " << xyz(d.agent_initial_position_m) << " / " << xyz(d.agent_final_position_m) << " m\n"
      << "  agent displacement   " << xyz(d.agent_displacement_m) << " m\n"
      << "  agent orientation    " << d.agent_initial_orientation_deg << " -> " << d.agent_final_orientation_deg << " deg\n"
      << "  ball initial / final " << xyz(d.ball_initial_position_m) << " / " << xyz(d.ball_final_position_m) << " m\n"
      << "  ball displacement    " << xyz(d.ball_displacement_m) << " m\n"
      << "  simulation time      " << d.simulation_time_s << " s\n";
}

}  // namespace

void addRunCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("run", "Run the configured behaviour numExp times and print what was measured");
  struct Args {
    std::string config;
    bool json = false;
    std::string trace, plot, record, simulator, behaviour;
    std::optional<std::uint64_t> seed;
    int experiments = 0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("CONFIG", args->config, "the config file")->required();
  cmd->add_flag("--json", args->json, "print one JSON object per experiment, in an array");
  addSeedOption(*cmd, args->seed);
  cmd->add_option("--trace", args->trace, "write every simulated cycle to this CSV file");
  cmd->add_option("--plot", args->plot, "draw the torso's and the ball's paths to this SVG file");
  cmd->add_option("--record", args->record, "record a replay (every body, every cycle) to this file for `skillforge view`");
  addSimulatorOption(*cmd, args->simulator);
  addBehaviourOption(*cmd, args->behaviour, "run this behaviour file");
  auto* experiments = cmd->add_option("--experiments", args->experiments,
                                      "run N experiments instead of the config's numExp (a validation: 20 with noise)");
  cmd->callback([args, experiments, &exit_code] {
    kernel::PluginRegistry registry(kernel::PluginRegistry::defaultSearchPath());
    kernel::RunJob job(args->config, registry, args->seed,
                       {simulatorReplacement(args->simulator), behaviourReplacement(args->behaviour),
                        experiments->count() ? std::optional<int>(args->experiments) : std::nullopt});
    // A simulator that fails leaves its debugging files (a server's log) beside what was asked for.
    for (const std::string* file : {&args->record, &args->trace, &args->plot})
      if (!file->empty()) {
        job.setup().setDiagnosticsDir(std::filesystem::path(*file).parent_path());
        break;
      }
    std::unique_ptr<kernel::TraceWriter> trace;
    if (!args->trace.empty()) trace = std::make_unique<kernel::TraceWriter>(args->trace);
    kernel::TrajectoryPlot plot(job.setup().behaviour().behaviourName());
    const bool plotting = !args->plot.empty();
    std::unique_ptr<kernel::ReplayRecorder> replay;
    if (!args->record.empty())
      replay = std::make_unique<kernel::ReplayRecorder>(job.setup().behaviour().behaviourName());
    const kernel::CycleObserver observer =
        kernel::allOf({trace ? trace->observer() : kernel::CycleObserver{},
                       plotting ? plot.observer() : kernel::CycleObserver{},
                       replay ? replay->observer() : kernel::CycleObserver{}});
    const auto started = std::chrono::steady_clock::now();
    const std::vector<skillforge::ExperimentOutcome> results = job.run(observer);
    if (plotting) plot.write(args->plot);
    if (replay) replay->write(args->record);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

    bool any_failed = false;
    nlohmann::ordered_json all = nlohmann::ordered_json::array();
    double simulated_s = 0;
    for (std::size_t k = 0; k < results.size(); ++k) {
      any_failed = any_failed || !results[k].failure.empty();
      simulated_s += results[k].simulation_time_s;
      if (args->json) all.push_back(kernel::toJson(results[k]));
      else printText(results[k], static_cast<int>(k), std::cout);
    }
    if (args->json) std::cout << all.dump(2) << '\n';
    else {
      if (results.size() > 1) std::cout << kernel::describe(kernel::summarize(results));
      std::cout << std::setprecision(1) << "simulated " << simulated_s << " s in " << wall_s << " s wall ("
                << (wall_s > 0 ? simulated_s / wall_s : 0) << "x real time)\n";
    }
    exit_code = any_failed ? 1 : 0;
  });
}

}  // namespace skillforge::cli
