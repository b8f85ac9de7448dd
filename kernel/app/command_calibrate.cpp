// skillforge calibrate DOMAIN [--out FILE]: measure each action of a planning domain on the
// simulator and write the domain with the measured values.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "experiment_options.hpp"
#include "skillforge/error.hpp"
#include "tools/calibration.hpp"

namespace skillforge::cli {

void addCalibrateCommand(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("calibrate", "Measure what each action of a planning domain does on the simulator");
  struct Args {
    std::string domain, out, simulator;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("DOMAIN", args->domain, "the domain file (with Behaviours = { ... })")->required();
  cmd->add_option("--out", args->out, "where the calibrated domain goes (default: print it)");
  addSimulatorOption(*cmd, args->simulator);
  cmd->callback([args, &exit_code] {
    kernel::PluginRegistry registry(kernel::PluginRegistry::defaultSearchPath());
    const kernel::PlanningDomain domain = kernel::PlanningDomain::read(args->domain);
    if (!args->out.empty() && !std::ofstream(args->out, std::ios::app))
      throw InputError(args->out + ": cannot write the calibrated domain here");
    const auto measured = kernel::calibrateDomain(domain, registry, simulatorReplacement(args->simulator),
                                                  std::filesystem::path(args->out).parent_path().string());
    const std::string text = kernel::calibratedDomainText(domain, measured, args->out.empty() ? args->domain : args->out);
    int falls = 0;
    for (const auto& m : measured) {
      falls += m.falls;
      std::cerr << std::fixed << std::setprecision(3) << std::left << std::setw(14) << m.action << " time " << m.time_s.mean
                << " s  dx " << m.dx_m.mean << " m  dy " << m.dy_m.mean << " m  turn " << std::setprecision(1)
                << m.dtheta_deg.mean << " deg  (" << m.runs << " runs, " << m.falls << " falls)\n";
    }
    if (args->out.empty()) {
      std::cout << text;
    } else {
      std::ofstream(args->out) << text;
      std::cerr << "calibrated domain: " << args->out << '\n';
    }
    exit_code = falls == 0 ? 0 : 1;
  });
}

}  // namespace skillforge::cli
