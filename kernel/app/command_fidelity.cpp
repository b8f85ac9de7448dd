// skillforge fidelity [--simulator CONFIG] [--captures DIR] [--recordings DIR] [--noisy-runs DIR]
// [--only NAME,...] [--out DIR] [--json]: replay the official server's captures on a simulator, run
// its recordings' configs there, and its noisy runs' as often, and report how closely it follows
// the server.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "core/config_file.hpp"
#include "core/nearest_name.hpp"
#include "core/plugin_objects.hpp"
#include "core/plugin_selection.hpp"
#include "experiment_options.hpp"
#include "tools/fidelity.hpp"
#include "tools/noisy_runs.hpp"
#include "tools/recording_fidelity.hpp"

namespace skillforge::cli {
namespace {

void printRecordings(const std::vector<kernel::RecordingFidelity>& recordings) {
  if (recordings.empty()) return;
  std::cout << "\nrecordings of the server (simulated - server)      ball m   displ. m  turn deg  joints RMS deg   torso m\n";
  int held = 0;
  for (const auto& r : recordings) {
    held += r.misses.empty() ? 1 : 0;
    const std::size_t worst = r.difference.worstJoint();
    std::cout << std::left << std::setw(11) << r.set << std::setw(30) << r.name << std::right << std::fixed
              << std::setprecision(3) << std::setw(9)
              << std::hypot(r.simulated.ball_displacement_m.x, r.simulated.ball_displacement_m.y) -
                     std::hypot(r.server.ball_displacement_m.x, r.server.ball_displacement_m.y)
              << std::setw(10) << r.displacement_error_m << std::setprecision(1) << std::setw(10)
              << r.difference.agent_turn_deg << std::setprecision(2) << std::setw(8)
              << r.difference.joint_angle_rms_deg << " " << std::left << std::setw(6) << kJoints[worst].name << std::right
              << std::setprecision(4) << std::setw(10) << r.difference.torso_height_rms_m << "  "
              << (r.misses.empty() ? "holds" : "MISSES: ");
    for (std::size_t k = 0; k < r.misses.size(); ++k) std::cout << (k ? "; " : "") << r.misses[k];
    std::cout << '\n';
  }
  std::cout << held << " of " << recordings.size() << " recordings hold\n";
}

void printNoisyRuns(const std::vector<kernel::NoisyRunsFidelity>& walks) {
  if (walks.empty()) return;
  std::cout << "\nnoisy runs of the server (server | simulated)   falls       mean ball m      mean displ. m        sd m          mean turn deg      sd deg\n";
  int held = 0;
  const auto length = [](const kernel::Spread& s) { return std::hypot(s.mean_displacement_m.x, s.mean_displacement_m.y); };
  for (const auto& w : walks) {
    held += w.misses.empty() ? 1 : 0;
    std::cout << std::left << std::setw(30) << w.name << std::right << std::fixed << std::setw(5) << w.server.falls << " |"
              << std::setw(3) << w.simulated.falls << std::setprecision(2) << std::setw(9) << w.server.mean_ball_distance_m << " |"
              << std::setw(6) << w.simulated.mean_ball_distance_m << std::setw(9) << length(w.server) << " |"
              << std::setw(6) << length(w.simulated) << std::setw(8) << w.server.sd_displacement_m << " |" << std::setw(5)
              << w.simulated.sd_displacement_m << std::setprecision(1) << std::setw(9) << w.server.mean_turn_deg << " |"
              << std::setw(7) << w.simulated.mean_turn_deg << std::setw(7) << w.server.sd_turn_deg << " |" << std::setw(5)
              << w.simulated.sd_turn_deg << "  " << (w.misses.empty() ? "holds" : "MISSES: ");
    for (std::size_t k = 0; k < w.misses.size(); ++k) std::cout << (k ? "; " : "") << w.misses[k];
    std::cout << '\n';
  }
  std::cout << held << " of " << walks.size() << " walks' and kicks' noisy runs hold\n";
}

// --only: the recordings and noisy runs named, each name of at least one of them.
void keepOnly(const std::vector<std::string>& names, std::vector<kernel::ServerRecording>& recorded,
              std::vector<kernel::NoisyRuns>& noisy) {
  std::vector<std::string> known;
  for (const auto& r : recorded) known.push_back(r.name);
  for (const auto& w : noisy) known.push_back(w.name);
  for (const std::string& name : names)
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      const std::string nearest = kernel::nearestName(name, known);
      throw InputError("--only " + name + ": no recording or noisy runs of that name" +
                       (nearest.empty() ? std::string(" (skillforge fidelity without --only names them all)") : " (did you mean " + nearest + "?)"));
    }
  const auto unnamed = [&names](const auto& item) { return std::find(names.begin(), names.end(), item.name) == names.end(); };
  recorded.erase(std::remove_if(recorded.begin(), recorded.end(), unnamed), recorded.end());
  noisy.erase(std::remove_if(noisy.begin(), noisy.end(), unnamed), noisy.end());
}

}  // namespace

void addFidelityCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("fidelity", "Replay the official server's recordings on a simulator and compare");
  struct Args {
    std::string config, captures = "tests/data/simspark-captures", recordings = "tests/data/server-recordings",
                noisy_runs = "tests/data/server-noisy-runs", out;
    std::vector<std::string> only;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  addSimulatorOption(*cmd, args->config);
  cmd->add_option("--captures", args->captures, "the simspark-captures folder");
  cmd->add_option("--recordings", args->recordings,
                  "the server recordings (set/name/ with run.cfg, server.csv, outcome.json; \"\": none)");
  cmd->add_option("--noisy-runs", args->noisy_runs,
                  "the server's noisy runs of the walks and kicks (name/ with run.cfg, outcomes.json; \"\": none)");
  cmd->add_option("--only", args->only, "run only the recordings and noisy runs of these names (e.g. walk_Back,side_kick_left)")
      ->delimiter(',');
  cmd->add_option("--out", args->out, "write overlay plots (SVG) of recorded and simulated signals, and motion.csv, here");
  cmd->add_flag("--json", args->json, "print the report as JSON");
  cmd->callback([args, &exit_code] {
    kernel::PluginRegistry registry(kernel::PluginRegistry::defaultSearchPath());
    std::optional<Value> group = simulatorReplacement(args->config);
    if (!group) group = Value::group();
    const kernel::SelectedPlugin selected = kernel::selectSimulator(registry, Value::group(), group);
    const auto simulator = kernel::makeSimulator(*selected.plugin, SimulatorContext{selected.settings, 1, {}});
    // Every folder read before anything runs: a broken one is reported at once.
    std::vector<kernel::ServerRecording> recorded =
        args->recordings.empty() ? std::vector<kernel::ServerRecording>{} : kernel::readServerRecordings(args->recordings);
    kernel::NoisyRunsSet noisy_runs = args->noisy_runs.empty() ? kernel::NoisyRunsSet{} : kernel::readNoisyRuns(args->noisy_runs);
    if (!args->only.empty()) keepOnly(args->only, recorded, noisy_runs.walks);
    const kernel::FidelityReport r = kernel::measureFidelity(*simulator, args->captures, args->out);
    const std::vector<kernel::RecordingFidelity> recordings = kernel::measureRecordings(recorded, registry, group);
    const std::vector<kernel::NoisyRunsFidelity> noisy = kernel::measureNoisyRuns(noisy_runs, registry, group);
    if (!args->out.empty())
      for (const auto& walk : noisy)
        kernel::writeEndingsPlot(walk, std::string(selected.plugin->info().name), std::filesystem::path(args->out) / ("noisy_runs_" + walk.name + ".svg"));
    if (args->json) {
      nlohmann::ordered_json report = kernel::toJson(r);
      report["recordings"] = kernel::toJson(recordings);
      report["noisy_runs"] = kernel::toJson(noisy);
      std::cout << report.dump(2) << '\n';
    } else {
      std::cout << std::fixed << std::setprecision(3) << "standing: foot force " << r.stand_force_simulated_n
                << " N (recorded " << r.stand_force_recorded_n << "), torso height " << r.stand_height_simulated_m
                << " m (recorded " << r.stand_height_recorded_m << ")\n";
      for (const auto& j : r.joints)
        std::cout << "motion: " << j.name << " RMS " << j.rms << " deg, max " << j.max_abs << " deg (it moved "
                  << j.recorded_range << " deg)\n";
      std::cout << "motion: gyro RMS " << r.gyro_x.rms << ", " << r.gyro_y.rms << ", " << r.gyro_z.rms
                << " deg/s; torso height RMS " << r.torso_height.rms << " m\n"
                << "ball: stops at " << r.ball_stop_simulated_m << " m after " << r.ball_stop_time_simulated_s
                << " s (recorded " << r.ball_stop_recorded_m << " m, " << r.ball_stop_time_recorded_s << " s)\n";
      printRecordings(recordings);
      printNoisyRuns(noisy);
    }
    exit_code = 0;
  });
}

}  // namespace skillforge::cli
