// skillforge fidelity [--simulator CONFIG] [--captures DIR] [--out DIR] [--json]: replay the
// official server's recordings on a simulator and report how closely it follows them.
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "config_file.hpp"
#include "fidelity.hpp"
#include "plugin_objects.hpp"
#include "plugin_selection.hpp"
#include "simulator_option.hpp"

namespace skillforge::cli {

void addFidelityCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("fidelity", "Replay the official server's recordings on a simulator and compare");
  struct Args {
    std::string config, captures = "tests/data/simspark-captures", out;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  addSimulatorOption(*cmd, args->config);
  cmd->add_option("--captures", args->captures, "the simspark-captures folder");
  cmd->add_option("--out", args->out, "write overlay plots (SVG) of recorded and simulated signals, and motion.csv, here");
  cmd->add_flag("--json", args->json, "print the report as JSON");
  cmd->callback([args, &exit_code] {
    kernel::PluginRegistry registry(kernel::PluginRegistry::defaultSearchPath());
    const kernel::SelectedPlugin selected =
        kernel::selectSimulator(registry, Value::group(), simulatorReplacement(args->config));
    const auto simulator = kernel::makeSimulator(*selected.plugin, SimulatorContext{selected.settings, 1, {}});
    const kernel::FidelityReport r = kernel::measureFidelity(*simulator, args->captures, args->out);
    if (args->json) {
      std::cout << kernel::toJson(r).dump(2) << '\n';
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
    }
    exit_code = 0;
  });
}

}  // namespace skillforge::cli
